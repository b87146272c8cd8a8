"""The acceptable band of a 1-D sweep: where a controller's metric leaves it.

    [band]
    metric = "rms_epose"     # default
    relative = 1.10          # inside while the metric is at most 110 % of its value at the first swept point
    # or: max = 0.005        # inside while the metric is at most 5 mm (and, with `min`, at least `min`)
    statistic = "mean"       # over the random draws at each swept value: mean, p5 … p95, max
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from wmrlab.core.metrics import METRIC_NAMES
from wmrlab.scenario.errors import field_error

MetricName = Literal[METRIC_NAMES]  # type: ignore[valid-type]
Statistic = Literal["mean", "p5", "p25", "p50", "p75", "p95", "max"]


class BandSpec(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True, strict=True)

    metric: MetricName = "rms_epose"
    max: float | None = None
    min: float | None = None
    relative: float | None = Field(None, gt=0)
    statistic: Statistic = "mean"

    @model_validator(mode="after")
    def _bounds(self):
        if (self.max is None) == (self.relative is None):
            raise ValueError("give exactly one of `max` (an absolute upper bound) and `relative` (a multiple of "
                             "the value at the first swept point)")
        if self.min is not None and self.max is not None and not self.min < self.max:
            raise field_error("min", self.min, f"must be below max = {self.max:g}")
        if self.min is not None and self.relative is not None:
            raise field_error("min", self.min, "only with an absolute `max`")
        return self

    def limits(self, first: float) -> tuple[float, float]:
        """[low, high] of the band, given the statistic's value at the first swept point."""
        if self.relative is not None:
            return -float("inf"), self.relative * first
        return (-float("inf") if self.min is None else self.min), self.max

    def describe(self) -> str:
        if self.relative is not None:
            return f"{self.statistic} {self.metric} <= {self.relative:g} × its value at the first swept point"
        low = "" if self.min is None else f"{self.min:g} <= "
        return f"{low}{self.statistic} {self.metric} <= {self.max:g}"
