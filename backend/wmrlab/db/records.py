"""Immutable snapshots of stored rows: what the repositories hand out (never live ORM objects)."""

from __future__ import annotations

from dataclasses import dataclass, field
from datetime import datetime
from typing import Any

from wmrlab.db.job_states import JobKind, JobStatus
# A run's and a tuning's records are declared in wmrlab.records, below the reports that read them; the
# repositories hand them out from here too.
from wmrlab.records.runs import RUN_FLAGS, RUN_METRICS, RUN_REALISM_METRICS, RunRecord  # noqa: F401
from wmrlab.records.tunings import TuningRecord  # noqa: F401


@dataclass(frozen=True)
class JobRecord:
    """A stored job; `kind` is text only for a task this wmrlab does not know (the dispatcher fails it)."""

    id: int
    kind: JobKind | str
    status: JobStatus
    payload: dict[str, Any]
    progress: float
    attempts: int
    max_attempts: int
    cancel_requested: bool
    error: str | None
    result: dict[str, Any] | None
    lease_owner: str | None
    lease_expires_at: datetime | None
    idempotency_key: str | None
    created_at: datetime
    started_at: datetime | None
    finished_at: datetime | None
    updated_at: datetime

    @property
    def run_ids(self) -> list[int]:
        return list((self.result or {}).get("run_ids", []))

    @property
    def tuning_id(self) -> int | None:
        return (self.result or {}).get("tuning_id")


@dataclass(frozen=True)
class Lease:
    """The fencing token of one execution attempt: writes succeed only while it is still the job's lease."""

    job_id: int
    owner: str
    attempt: int


@dataclass(frozen=True)
class ClaimedJob:
    job: JobRecord
    lease: Lease


@dataclass(frozen=True)
class EventRecord:
    id: int
    job_id: int
    event: str
    data: dict[str, Any]
    created_at: datetime


@dataclass(frozen=True)
class NewRun:
    """A computed run on its way into the database."""

    slot: int
    controller: str
    content_hash: str
    scenario_hash: str
    scenario_body: dict[str, Any]  # controller-independent part
    scenario: dict[str, Any]  # normalised, as simulated
    gains: dict[str, float]
    metrics: dict[str, Any]
    series: bytes | None
    series_shape: tuple[int, int] | None
    series_channels: list[str] | None
    series_encoding: str | None
    provenance: dict[str, Any]
    name: str | None = None
    notes: str | None = None
    tags: list[str] = field(default_factory=list)
    tuning_id: int | None = None
