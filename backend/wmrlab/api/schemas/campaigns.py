"""Request and response bodies of /api/campaigns."""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, Field

from wmrlab.api.schemas.common import JobStatusName
from wmrlab.api.schemas.jobs import JobPublic, Labelled
from wmrlab.api.schemas.records import record_fields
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


# A campaign's stored fields the index lists; its page adds those of _DETAIL (its status is its job's).
_DETAIL = ("seed", "content_hash", "tuning_id", "elapsed", "spec", "layout")
_BRIEF = record_fields(CampaignRecord, name="CampaignBriefFields", exclude=(*_DETAIL, "status", "summary"))


class CampaignBrief(_BRIEF):
    status: JobStatusName
    kind: str = Field(description='"sweep", "2-D grid", "Monte Carlo" or "sweep × Monte Carlo"')
    labels: list[str]

    @classmethod
    def of(cls, record: CampaignRecord, status: str) -> CampaignBrief:
        """`status` is its job's (`CampaignStore.state`)."""
        stored = {name: getattr(record, name) for name in _BRIEF.model_fields}
        return cls(**stored, status=str(status), kind=campaign_kind(record.spec), labels=record.labels)


class CampaignPublic(CampaignBrief, record_fields(CampaignRecord, include=_DETAIL, descriptions={
        "tuning_id": "The robust tuning run before the campaign, if any",
        "spec": "The normalised spec, every gain explicit",
        "layout": "labels, controllers, varied quantities and grid axes"})):
    error: str | None = Field(description="Why its job failed")
    summary: dict[str, Any] | None = Field(description="Per controller: statistics, worst cases; per grid point; "
                                                       "the band (wmrlab.campaigns.statistics.summarise)")
    samples: list[SampleRow] | None = None

    @classmethod
    def of(cls, record: CampaignRecord, status: str, *, error: str | None = None, summary: dict | None = None,
           samples: list[dict[str, Any]] | None = None) -> CampaignPublic:
        brief = CampaignBrief.of(record, status)
        return cls(**brief.model_dump(), **{name: getattr(record, name) for name in _DETAIL}, error=error,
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
