"""A stored run's record and the names of its metric columns."""

from __future__ import annotations

from dataclasses import asdict, dataclass
from datetime import datetime
from typing import Any

import numpy as np

from wmrlab.core.metrics import METRIC_NAMES, REALISM_METRIC_NAMES

# Every metric column of a run, in the order of wmrlab.core.metrics.Metrics.
RUN_METRICS: tuple[str, ...] = METRIC_NAMES
# The realism layers' metric columns: None for a run without them, and then absent from its record.
RUN_REALISM_METRICS: tuple[str, ...] = REALISM_METRIC_NAMES
RUN_FLAGS: tuple[str, ...] = ("diverged", "diverged_at", "samples")


@dataclass(frozen=True)
class RunRecord:
    """A stored run; `scenario` and `provenance` are filled only when the full record was asked for."""

    id: int
    job_id: int | None
    tuning_id: int | None
    scenario_id: int
    scenario_hash: str
    content_hash: str
    name: str | None
    notes: str | None
    tags: list[str]
    controller: str
    trajectory: str
    initial_pose: list[float]
    disturbance_amplitude: float
    duration: float
    dt: float
    gains: dict[str, float]
    metrics: dict[str, float | None]
    diverged: bool
    diverged_at: float | None
    samples: int
    created_at: datetime
    scenario: dict[str, Any] | None = None
    provenance: dict[str, Any] | None = None

    def as_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass(frozen=True)
class StoredRun:
    """A stored run's full record and its full-resolution series as stored: the channels' names and a
    samples × channels array."""

    record: RunRecord
    channels: tuple[str, ...]
    values: np.ndarray
