"""Request and response bodies of /api/jobs."""

from __future__ import annotations

from datetime import datetime
from typing import Annotated, Any, Literal

from pydantic import BaseModel, Field, field_validator

from wmrlab.api.schemas.common import JobStatusName, Strict
from wmrlab.api.schemas.records import record_fields
from wmrlab.db.job_states import JobKind
from wmrlab.db.records import JobRecord
from wmrlab.scenario.controller_name import ControllerList, ControllerName

Tag = Annotated[str, Field(min_length=1, max_length=64)]


class Labelled(Strict):
    name: str | None = Field(None, max_length=200, description="Name of the runs this job stores")
    tags: list[Tag] = Field(default_factory=list, max_length=20)
    notes: str | None = Field(None, max_length=10_000)


class SimulateJobCreate(Labelled):
    """One scenario simulated with each listed controller (default: the scenario's own)."""

    kind: Literal["simulate"]
    scenario: dict[str, Any] = Field(description="A scenario as in experiments/*.toml (wmrlab.scenario.ScenarioSpec)")
    controllers: ControllerList | None = None
    gains: dict[ControllerName, dict[str, float]] | None = Field(
        None, description="Gains per controller; missing gains take the controller's defaults")
    force: bool = Field(False, description="Simulate even if a run with the same hash is stored")
    tuning: int | None = Field(None, ge=1, le=2**62, description=(
        "A stored tuning's best gains on this scenario: its controller, the runs labelled with the tuning "
        "(no controllers or gains)"))

    @field_validator("controllers")
    @classmethod
    def _distinct(cls, value: list[str] | None) -> list[str] | None:
        if value is not None and len(set(value)) != len(value):
            raise ValueError("each controller at most once")
        return value


class TuneJobCreate(Labelled):
    """A GA tuning (a tuning spec as in experiments/tuning/*.toml, scenarios inline)."""

    kind: Literal["tune"]
    spec: dict[str, Any]


JobCreate = Annotated[SimulateJobCreate | TuneJobCreate, Field(discriminator="kind")]


class CompilingPublic(BaseModel):
    """A running job waiting for one of its loops to compile (the first run on this machine)."""

    loop: str = Field(description="The loop compiled, e.g. 'the BSC+NPID loop'")
    message: str = Field(description="'compiling the BSC+NPID loop, first run on this machine'")
    since: datetime
    elapsed_seconds: float


# The job record's fields the API serves as stored; what it leaves out is the queue's own bookkeeping (leases,
# idempotency keys) and what it reads out of the payload and the result instead.
_JOB_FIELDS = record_fields(JobRecord, name="JobFields", exclude=(
    "kind", "status", "payload", "result", "lease_owner", "lease_expires_at", "idempotency_key"))


class JobPublic(_JOB_FIELDS):
    """A job: its record's fields, with what its payload and result say (runs, tuning, controllers)."""

    kind: str
    status: JobStatusName
    run_ids: list[int]
    reused_run_ids: list[int]
    tuning_id: int | None
    campaign_id: int | None = Field(None, description="The campaign a campaign job ran")
    benchmark_id: int | None = Field(None, description="The benchmark a benchmark job ran")
    name: str | None
    tags: list[str]
    controllers: list[str]
    compiling: CompilingPublic | None = Field(
        None, description="Set while the job waits for a loop to compile (the first run on this machine)")

    @classmethod
    def of(cls, job: JobRecord) -> JobPublic:
        payload, result = job.payload, job.result or {}
        if job.kind == JobKind.TUNE:
            controllers = [payload.get("spec", {}).get("controller")]
        elif job.kind == JobKind.CAMPAIGN:
            controllers = [c.get("controller") for c in payload.get("spec", {}).get("controllers", [])]
        else:
            controllers = [r["scenario"]["controller"] for r in payload.get("runs", [])]
        # status as a plain str: pydantic 2.6 (the lower bound) refuses a StrEnum member for a Literal
        stored = {name: getattr(job, name) for name in _JOB_FIELDS.model_fields}
        return cls(
            **stored, kind=job.kind, status=str(job.status),
            run_ids=result.get("run_ids", []), reused_run_ids=result.get("reused_run_ids", []),
            tuning_id=result.get("tuning_id"), campaign_id=result.get("campaign_id"),
            benchmark_id=result.get("benchmark_id"), name=payload.get("name"), tags=payload.get("tags") or [],
            controllers=[c for c in controllers if c],
        )


class JobDetail(JobPublic):
    payload: dict[str, Any] = Field(description="What the job runs: normalised scenarios or tuning spec")

    @classmethod
    def of(cls, job: JobRecord) -> JobDetail:
        return cls(**JobPublic.of(job).model_dump(), payload=job.payload)


class JobPage(BaseModel):
    items: list[JobPublic]
    total: int
    limit: int
    offset: int
