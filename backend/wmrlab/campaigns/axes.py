"""How one quantity varies: a grid axis (listed values, a linspace, percentages of the base value) or a random
draw per sample (uniform, normal truncated to bounds, uniform within ±p % of the base value).

    [vary.disturbance.amplitude]
    linspace = [0.0, 12.0, 25]          # grid: 25 values from 0 to 12
    [vary.plant.mass]
    within_percent = 10                 # random: uniform in ±10 % of the base scenario's mass
    [vary.initial_pose.theta]
    normal = { mean = 0.0, std = 0.5, low = -1.5, high = 1.5 }
    [vary.plant.engine]
    values = ["wmrlab", "mujoco"]       # grid: every sample in wmrlab's own model and in MuJoCo
"""

from __future__ import annotations

from typing import ClassVar, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, model_validator
from scipy.stats import truncnorm

from wmrlab.core.engines.spec import ENGINES
from wmrlab.scenario.errors import field_error

MAX_AXIS_VALUES = 10_000
_FORMS = ("values", "linspace", "percent", "uniform", "within_percent", "normal")
GRID_FORMS = ("values", "linspace", "percent")


class NormalSpec(BaseModel):
    """A normal distribution truncated to [low, high] (default mean ± 3 std)."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True, strict=True)

    mean: float
    std: float = Field(gt=0)
    low: float | None = None
    high: float | None = None

    @property
    def bounds(self) -> tuple[float, float]:
        low = self.mean - 3.0 * self.std if self.low is None else self.low
        high = self.mean + 3.0 * self.std if self.high is None else self.high
        return low, high

    @model_validator(mode="after")
    def _ordered(self):
        low, high = self.bounds
        if not low < high:
            raise field_error("high", high, f"must exceed low = {low:g}")
        return self


class AxisSpec(BaseModel):
    """Exactly one of the forms; `values`, `linspace` and `percent` make grid axes, the others random draws."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True, strict=True)

    values: list[float] | None = Field(None, min_length=1, max_length=MAX_AXIS_VALUES)
    linspace: list[float] | None = Field(None, description="[start, stop, count]")
    percent: list[float] | None = Field(None, min_length=1, max_length=MAX_AXIS_VALUES)
    uniform: list[float] | None = Field(None, description="[low, high]")
    within_percent: float | None = Field(None, gt=0, lt=100)
    normal: NormalSpec | None = None

    @model_validator(mode="after")
    def _one_form(self):
        given = [name for name in _FORMS if getattr(self, name) is not None]
        if len(given) != 1:
            raise ValueError(f"give exactly one of {', '.join(_FORMS)} (got {', '.join(given) or 'none'})")
        if self.linspace is not None:
            if len(self.linspace) != 3:
                raise field_error("linspace", self.linspace, "allowed: [start, stop, count]")
            count = self.linspace[2]
            if count != int(count) or not 1 <= count <= MAX_AXIS_VALUES:
                raise field_error("linspace", self.linspace,
                                  f"count must be a whole number from 1 to {MAX_AXIS_VALUES}")
        if self.uniform is not None and (len(self.uniform) != 2 or not self.uniform[0] < self.uniform[1]):
            raise field_error("uniform", self.uniform, "allowed: [low, high] with low < high")
        if self.percent is not None and any(p <= -100 for p in self.percent):
            raise field_error("percent", self.percent, "every percentage must exceed -100")
        return self

    @property
    def form(self) -> str:
        return next(name for name in _FORMS if getattr(self, name) is not None)

    @property
    def kind(self) -> Literal["grid", "random"]:
        return "grid" if self.form in GRID_FORMS else "random"

    @property
    def relative(self) -> bool:
        """Given relative to the base scenario's value."""
        return self.form in ("percent", "within_percent")

    def grid_values(self, base: float | None) -> np.ndarray:
        """The axis's values (grid forms only)."""
        if self.values is not None:
            return np.asarray(self.values, dtype=float)
        if self.linspace is not None:
            start, stop, count = self.linspace
            return np.linspace(start, stop, int(count))
        return base * (1.0 + np.asarray(self.percent, dtype=float) / 100.0)

    def support(self, base: float | None) -> tuple[float, float]:
        """The smallest and largest value this axis can give."""
        if self.kind == "grid":
            values = self.grid_values(base)
            return float(values.min()), float(values.max())
        if self.uniform is not None:
            return float(self.uniform[0]), float(self.uniform[1])
        if self.normal is not None:
            return self.normal.bounds
        spread = abs(base) * self.within_percent / 100.0
        return base - spread, base + spread

    def draw(self, rng: np.random.Generator, count: int, base: float | None) -> np.ndarray:
        """`count` random values (random forms only), from `rng` alone."""
        if self.normal is not None:
            low, high = self.normal.bounds
            mean, std = self.normal.mean, self.normal.std
            # inverse CDF of the truncated normal: one uniform number per draw, nothing rejected
            return truncnorm.ppf(rng.random(count), (low - mean) / std, (high - mean) / std, loc=mean, scale=std)
        low, high = self.support(base)
        return rng.uniform(low, high, count)


class EngineAxisSpec(BaseModel):
    """`plant.engine` as a grid axis: the physics engines every sample runs in, by name. On the grid (and in
    a result's parameters) an engine is its index in `ENGINES`: 0 wmrlab's own model, 1 MuJoCo."""

    model_config = ConfigDict(extra="forbid", frozen=True, strict=True)

    values: list[Literal[ENGINES]] = Field(min_length=1, max_length=len(ENGINES))  # type: ignore[valid-type]

    @model_validator(mode="after")
    def _distinct(self):
        if len(set(self.values)) != len(self.values):
            raise field_error("values", self.values, f"each engine once; allowed: {', '.join(ENGINES)}")
        return self

    form: ClassVar[str] = "values"
    kind: ClassVar[str] = "grid"
    relative: ClassVar[bool] = False

    def grid_values(self, base: float | None) -> np.ndarray:
        return np.array([ENGINES.index(name) for name in self.values], dtype=float)

    def support(self, base: float | None) -> tuple[float, float]:
        values = self.grid_values(base)
        return float(values.min()), float(values.max())
