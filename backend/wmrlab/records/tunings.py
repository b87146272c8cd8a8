"""A stored tuning's record: its spec, best gains, result and per-generation history."""

from __future__ import annotations

from dataclasses import dataclass
from datetime import datetime
from typing import Any

from wmrlab.tuning.result import GenerationReport


@dataclass(frozen=True)
class TuningRecord:
    id: int
    job_id: int | None
    controller: str
    spec: dict[str, Any]
    seed: int | None
    best_gains: dict[str, float] | None
    best_objective: float | None
    stopped_by: str | None
    result: dict[str, Any] | None
    created_at: datetime
    finished_at: datetime | None
    history: list[GenerationReport]
