"""Response bodies of /api/tunings."""

from __future__ import annotations

from datetime import datetime
from typing import Any

from pydantic import BaseModel, Field

from wmrlab.api.schemas.common import JobStatusName
from wmrlab.db.records import TuningRecord
from wmrlab.db.repositories.tunings import TuningBriefRecord
from wmrlab.tuning.result import GenerationReport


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
    history: list[GenerationReport]

    @classmethod
    def of(cls, tuning: TuningRecord) -> TuningPublic:
        return cls(**tuning.__dict__)


class TuningBrief(BaseModel):
    """A tuning as the index lists it; `status` is its job's (null once that job was deleted)."""

    id: int
    job_id: int | None
    status: JobStatusName | None
    controller: str
    optimizer: str = Field(description='"ga", "de", "cmaes", "tpe", "random", …')
    objective: str | None
    best_objective: float | None
    stopped_by: str | None
    generations: int
    runs: int = Field(description="Stored runs of its tuned gains")
    created_at: datetime
    finished_at: datetime | None

    @classmethod
    def of(cls, record: TuningBriefRecord) -> TuningBrief:
        data = {k: v for k, v in record.__dict__.items() if k != "job_status"}
        return cls(**data, status=record.job_status)


class TuningPage(BaseModel):
    items: list[TuningBrief]
    total: int
    limit: int
    offset: int
