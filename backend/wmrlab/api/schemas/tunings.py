"""Response bodies of /api/tunings."""

from __future__ import annotations

from pydantic import BaseModel

from wmrlab.api.schemas.common import JobStatusName
from wmrlab.api.schemas.records import record_fields
from wmrlab.db.records import TuningRecord
from wmrlab.db.repositories.tunings import TuningBriefRecord


class TuningPublic(record_fields(TuningRecord)):
    """A stored tuning: its record as the repository hands it out."""

    @classmethod
    def of(cls, tuning: TuningRecord) -> TuningPublic:
        return cls(**tuning.__dict__)


class TuningBrief(record_fields(TuningBriefRecord, exclude=("job_status",), descriptions={
        "optimizer": '"ga", "de", "cmaes", "tpe", "random", …', "runs": "Stored runs of its tuned gains"})):
    """A tuning as the index lists it; `status` is its job's (null once that job was deleted)."""

    status: JobStatusName | None

    @classmethod
    def of(cls, record: TuningBriefRecord) -> TuningBrief:
        data = {k: v for k, v in record.__dict__.items() if k != "job_status"}
        return cls(**data, status=record.job_status)


class TuningPage(BaseModel):
    items: list[TuningBrief]
    total: int
    limit: int
    offset: int
