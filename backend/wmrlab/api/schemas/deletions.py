"""What a deletion removes and keeps, answered before it happens (GET …/deletion) and by the DELETE itself."""

from __future__ import annotations

from pydantic import BaseModel, Field

from wmrlab.db.repositories.deletions import DeletionPlan


class DeletionPart(BaseModel):
    what: str = Field(description='"runs", "time series", "job", "job events", "tuning", "campaign samples", …')
    count: int
    text: str = Field(description='The count and its kind: "1 run", "3 job events"')
    ids: list[int] = Field(description="The ids of runs, jobs, tunings, campaigns and benchmarks")


class DeletionPublic(BaseModel):
    target: str = Field(description='e.g. "job 4", "runs 3, 5"')
    removes: list[DeletionPart]
    keeps: list[DeletionPart]
    summary: str = Field(description="One sentence for a confirmation: what goes and what stays")

    @classmethod
    def of(cls, plan: DeletionPlan) -> DeletionPublic:
        def parts(items) -> list[DeletionPart]:
            return [DeletionPart(what=p.what, count=p.count, text=p.counted(), ids=list(p.ids)) for p in items if p.count]

        return cls(target=plan.target, removes=parts(plan.removes), keeps=parts(plan.keeps), summary=plan.summary())
