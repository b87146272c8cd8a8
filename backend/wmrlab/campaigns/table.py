"""A campaign's results as arrays: every sample's parameters and every controller's metrics on it.

The same shape whether the results were just computed (`run_campaign`) or read back from storage, so the
summary (`wmrlab.campaigns.statistics`) is computed the same way from either.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

import numpy as np

from wmrlab.core.kernel import M_NAMES
from wmrlab.core.metrics import Metrics


@dataclass(frozen=True)
class ResultTable:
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

    def metric(self, slot: int, name: str) -> np.ndarray:
        return self.metrics[slot, :, M_NAMES.index(name)]

    def diverged(self, slot: int) -> np.ndarray:
        return self.metric(slot, "diverged") > 0

    def sample_parameters(self, index: int) -> dict[str, float]:
        return {name: float(v) for name, v in zip(self.names, self.parameters[index])}

    def sample_metrics(self, slot: int, index: int) -> dict[str, Any]:
        return Metrics.from_vector(self.metrics[slot, index]).as_dict()

    def rows(self) -> Iterator[dict[str, Any]]:
        """One record per sample and controller: sample, slot, label, parameters, grid index, metrics."""
        for index in range(self.samples):
            parameters = self.sample_parameters(index)
            point = [int(i) for i in self.grid_index[index]]
            for slot, label in enumerate(self.labels):
                yield {"sample": index, "slot": slot, "label": label, "controller": self.controllers[slot],
                       "parameters": parameters, "grid_index": point, "draw": int(self.draw[index]),
                       "metrics": self.sample_metrics(slot, index)}
