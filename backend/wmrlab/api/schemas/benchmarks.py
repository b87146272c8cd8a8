"""Request and response bodies of /api/benchmarks."""

from __future__ import annotations

from datetime import datetime
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from wmrlab.api.schemas.jobs import JobPublic, Labelled


class BenchmarkCreate(Labelled):
    """A fair benchmark (a benchmark spec as in experiments/benchmarks/*.toml)."""

    spec: dict[str, Any] = Field(description="A benchmark spec (wmrlab.benchmark.BenchmarkSpec)")


class BenchmarkSubmitted(BaseModel):
    benchmark_id: int
    job: JobPublic


class BenchmarkPublic(BaseModel):
    id: int
    job_id: int | None
    name: str | None
    status: Literal["queued", "running", "succeeded", "failed", "cancelled"]
    error: str | None = Field(description="Why its job failed")
    done: int = Field(description="Finished cells (tunings)")
    total: int
    spec: dict[str, Any]
    elapsed: float | None
    report: dict[str, Any] | None = Field(description="Per-cell statistics, anytime curves and tests of the "
                                          "cells finished so far (wmrlab.benchmark.benchmark_report)")
    created_at: datetime
    finished_at: datetime | None


class BestRunCreate(BaseModel):
    """A cell of the leaderboard: its best seed's gains are simulated as a stored run."""

    model_config = ConfigDict(extra="forbid")

    controller: str = Field(max_length=64)
    scenario: str = Field(max_length=100)
    optimizer: str = Field(max_length=32)
