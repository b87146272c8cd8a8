"""A campaign's results as arrays: every sample's parameters and every controller's metrics on it.

The same shape whether the results were just computed (`run_campaign`) or read back from storage, so the
summary (`wmrlab.campaigns.statistics`) is computed the same way from either.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from wmrlab.core.kernel import M_NAMES, N_METRICS
from wmrlab.core.limits import LOST_TRACKING_EPOSE
from wmrlab.core.metrics import REALISM_METRIC_NAMES, Metrics

# The layout of a campaign whose samples have the realism layers: the kernel's metrics, then theirs
# (`realistic_kernel.REALISTIC_M_NAMES`); a sample without them holds NaN there.
REALISTIC_NAMES = M_NAMES + REALISM_METRIC_NAMES


@dataclass(frozen=True)
class ResultArrays:
    """labels/controllers: one per controller entry; names: the varied quantities; parameters (n, q);
    grid_names, grid_values, grid_index (n, g): the grid axes and each sample's point on them; draw (n,);
    metrics (controllers, n, len(M_NAMES)) in the kernel's metric layout."""

    labels: tuple[str, ...]
    controllers: tuple[str, ...]
    names: tuple[str, ...]
    parameters: np.ndarray
    grid_names: tuple[str, ...]
    grid_values: tuple[tuple[float, ...], ...]
    grid_index: np.ndarray
    draw: np.ndarray
    metrics: np.ndarray

    @property
    def samples(self) -> int:
        return self.parameters.shape[0]

    @property
    def grid_shape(self) -> tuple[int, ...]:
        return tuple(len(v) for v in self.grid_values)

    @property
    def realistic(self) -> bool:
        return self.metrics.shape[2] > N_METRICS

    @property
    def metric_names(self) -> tuple[str, ...]:
        """The metrics every sample has a column for: the thesis's, and the realism ones when `realistic`."""
        return REALISTIC_NAMES if self.realistic else M_NAMES

    def metric(self, slot: int, name: str) -> np.ndarray:
        return self.metrics[slot, :, self.metric_names.index(name)]

    def diverged(self, slot: int) -> np.ndarray:
        return self.metric(slot, "diverged") > 0

    def lost_tracking(self, slot: int) -> np.ndarray:
        """Not diverged, but final_epose above `LOST_TRACKING_EPOSE` (wmrlab.core.limits)."""
        final = self.metric(slot, "final_epose")
        return ~self.diverged(slot) & (np.nan_to_num(final, nan=0.0) > LOST_TRACKING_EPOSE)

    def sample_parameters(self, index: int) -> dict[str, float]:
        return {name: float(v) for name, v in zip(self.names, self.parameters[index])}

    def sample_metrics(self, slot: int, index: int) -> dict[str, Any]:
        """The sample's metrics; with the realism ones when that sample had the layers."""
        row = self.metrics[slot, index]
        if self.realistic and np.isfinite(row[N_METRICS]):
            return Metrics.from_vector(row).as_dict()
        return Metrics.from_vector(row[:N_METRICS]).as_dict()

    def rows(self) -> Iterator[dict[str, Any]]:
        """One record per sample and controller: sample, slot, label, parameters, grid index, metrics."""
        for index in range(self.samples):
            parameters = self.sample_parameters(index)
            point = [int(i) for i in self.grid_index[index]]
            for slot, label in enumerate(self.labels):
                yield {"sample": index, "slot": slot, "label": label, "controller": self.controllers[slot],
                       "parameters": parameters, "grid_index": point, "draw": int(self.draw[index]),
                       "metrics": self.sample_metrics(slot, index)}

    def layout(self) -> dict[str, Any]:
        """What it takes besides the rows to read a stored table back: labels, quantities, grid axes."""
        return {"labels": list(self.labels), "controllers": list(self.controllers), "names": list(self.names),
                "grid_names": list(self.grid_names), "grid_values": [list(v) for v in self.grid_values]}

    def sample_records(self) -> Iterator[dict[str, Any]]:
        """{sample, parameters, grid_index, draw} per sample, for storage."""
        for index in range(self.samples):
            yield {"sample": index, "parameters": self.sample_parameters(index),
                   "grid_index": [int(i) for i in self.grid_index[index]], "draw": int(self.draw[index])}

    def metric_records(self) -> Iterator[dict[str, Any]]:
        """{sample, slot, metrics} per sample and controller, for storage."""
        for index in range(self.samples):
            for slot in range(len(self.labels)):
                yield {"sample": index, "slot": slot, "metrics": self.sample_metrics(slot, index)}

    @classmethod
    def from_records(cls, layout: Mapping[str, Any], samples: Sequence[Mapping[str, Any]],
                     metrics: Iterable[Mapping[str, Any]]) -> ResultArrays:
        """The table of stored records (`layout()`, `sample_records()`, `metric_records()`); missing metric
        values (stored as NULL) read as NaN. The realism metrics are columns when any record has them."""
        names = tuple(layout["names"])
        count = len(samples)
        labels = tuple(layout["labels"])
        metrics = list(metrics)
        realistic = any(r["metrics"].get(REALISM_METRIC_NAMES[0]) is not None for r in metrics)
        columns = REALISTIC_NAMES if realistic else M_NAMES
        values = np.full((len(labels), count, len(columns)), np.nan)
        position = {int(s["sample"]): i for i, s in enumerate(samples)}
        for record in metrics:
            i = position.get(int(record["sample"]))
            if i is None:
                continue
            m = record["metrics"]
            row = [np.nan if m.get(name) is None else float(m[name]) for name in columns]
            row[M_NAMES.index("diverged")] = float(bool(m.get("diverged")))
            row[M_NAMES.index("diverged_at")] = -1.0 if m.get("diverged_at") is None else float(m["diverged_at"])
            values[int(record["slot"]), i] = row
        grid_names = tuple(layout["grid_names"])
        return cls(
            labels=labels, controllers=tuple(layout["controllers"]), names=names,
            parameters=np.array([[s["parameters"][n] for n in names] for s in samples],
                                dtype=float).reshape(count, len(names)),
            grid_names=grid_names, grid_values=tuple(tuple(v) for v in layout["grid_values"]),
            grid_index=np.array([s["grid_index"] for s in samples], dtype=np.int64).reshape(count, len(grid_names)),
            draw=np.array([s["draw"] for s in samples], dtype=np.int64), metrics=values,
        )
