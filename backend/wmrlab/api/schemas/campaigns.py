"""Request and response bodies of /api/campaigns."""

from __future__ import annotations

from datetime import datetime
from typing import Any

from pydantic import BaseModel, Field

from wmrlab.api.schemas.common import JobStatusName
from wmrlab.api.schemas.jobs import JobPublic, Labelled
from wmrlab.campaigns.kind import campaign_kind
from wmrlab.db.repositories.campaigns import CampaignRecord


class CampaignCreate(Labelled):
    """A robustness campaign (a campaign spec as in experiments/campaigns/*.toml, the base scenario inline)."""

    spec: dict[str, Any] = Field(description="A campaign spec (wmrlab.campaigns.CampaignSpec)")
    tune: bool = Field(False, description="First tune the spec's `tuning` table's controller against the campaign")


class CampaignSubmitted(BaseModel):
    campaign_id: int
    job: JobPublic


class SampleRow(BaseModel):
    """One sample: the varied quantities' values and each controller's metrics, in the order of `labels`."""

    sample: int
    parameters: dict[str, float]
    grid_index: list[int]
    draw: int
    metrics: list[dict[str, Any] | None]


class CampaignBrief(BaseModel):
    id: int
    job_id: int | None
    name: str | None
    status: JobStatusName
    kind: str = Field(description='"sweep", "2-D grid", "Monte Carlo" or "sweep × Monte Carlo"')
    done: int
    total: int
    labels: list[str]
    created_at: datetime
    finished_at: datetime | None

    @classmethod
    def of(cls, record: CampaignRecord, status: str) -> CampaignBrief:
        """`status` is its job's (`CampaignStore.state`)."""
        return cls(id=record.id, job_id=record.job_id, name=record.name, status=str(status),
                   kind=campaign_kind(record.spec), done=record.done,
                   total=record.total, labels=record.labels, created_at=record.created_at,
                   finished_at=record.finished_at)


class CampaignPublic(CampaignBrief):
    seed: int | None
    content_hash: str
    error: str | None = Field(description="Why its job failed")
    tuning_id: int | None = Field(description="The robust tuning run before the campaign, if any")
    elapsed: float | None
    spec: dict[str, Any] = Field(description="The normalised spec, every gain explicit")
    layout: dict[str, Any] | None = Field(description="labels, controllers, varied quantities and grid axes")
    summary: dict[str, Any] | None = Field(description="Per controller: statistics, worst cases; per grid point; "
                                                       "the band (wmrlab.campaigns.statistics.summarise)")
    samples: list[SampleRow] | None = None

    @classmethod
    def of(cls, record: CampaignRecord, status: str, *, error: str | None = None, summary: dict | None = None,
           samples: list[dict[str, Any]] | None = None) -> CampaignPublic:
        brief = CampaignBrief.of(record, status)
        return cls(**brief.model_dump(), seed=record.seed, content_hash=record.content_hash, error=error,
                   tuning_id=record.tuning_id, elapsed=record.elapsed, spec=record.spec, layout=record.layout,
                   summary=summary, samples=samples)


class CampaignPage(BaseModel):
    items: list[CampaignBrief]
    total: int
    limit: int
    offset: int


class SamplePage(BaseModel):
    labels: list[str]
    items: list[SampleRow]
    total: int
    limit: int
    offset: int


class SampleRunsCreate(BaseModel):
    model_config = {"extra": "forbid"}

    slots: list[int] | None = Field(None, min_length=1, max_length=12,
                                    description="Controller slots (default: every controller of the campaign)")


class CampaignPreset(BaseModel):
    """A campaign shipped in experiments/campaigns/ (`key` is its file name without .toml)."""

    key: str
    name: str
    description: str | None
    spec: dict[str, Any]
    samples: int
    simulations: int
    tunable: bool = Field(description="It has a `tuning` table: it can be submitted with `tune`")
