"""Response bodies of /api/tunings."""

from __future__ import annotations

from datetime import datetime
from typing import Any

from pydantic import BaseModel

from wmrlab.db.records import TuningRecord


class GenerationPublic(BaseModel):
    generation: int
    best: float
    mean: float
    worst: float
    best_gains: dict[str, float]
    evaluations: int
    elapsed: float
    eta: float | None


class TuningPublic(BaseModel):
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
    history: list[GenerationPublic]

    @classmethod
    def of(cls, tuning: TuningRecord) -> TuningPublic:
        return cls(**{**tuning.__dict__, "history": [g.as_dict() for g in tuning.history]})
