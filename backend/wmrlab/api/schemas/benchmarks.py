"""Request and response bodies of /api/benchmarks."""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, ConfigDict, Field

from wmrlab.api.schemas.common import JobStatusName
from wmrlab.api.schemas.jobs import JobPublic, Labelled
from wmrlab.api.schemas.records import record_fields
from wmrlab.db.repositories.benchmarks import BenchmarkRecord


class BenchmarkCreate(Labelled):
    """A fair benchmark (a benchmark spec as in experiments/benchmarks/*.toml)."""

    spec: dict[str, Any] = Field(description="A benchmark spec (wmrlab.benchmark.BenchmarkSpec)")


class BenchmarkSubmitted(BaseModel):
    benchmark_id: int
    job: JobPublic


# A benchmark's stored fields as its record holds them; its status is its job's (`status` of the record is the
# row's own), its report the one computed for the cells finished so far.
_BENCHMARK_FIELDS = record_fields(BenchmarkRecord, name="BenchmarkFields", exclude=("status", "report"),
                                  descriptions={"done": "Finished cells (tunings)"})


class BenchmarkPublic(_BENCHMARK_FIELDS):
    status: JobStatusName
    error: str | None = Field(description="Why its job failed")
    report: dict[str, Any] | None = Field(description="Per-cell statistics, anytime curves and tests of the "
                                          "cells finished so far (wmrlab.benchmark.benchmark_report)")


class BestRunCreate(BaseModel):
    """A cell of the leaderboard: its best seed's gains are simulated as a stored run."""

    model_config = ConfigDict(extra="forbid")

    controller: str = Field(max_length=64)
    scenario: str = Field(max_length=100)
    optimizer: str = Field(max_length=32)


_BRIEF = ("id", "job_id", "name", "done", "total", "created_at", "finished_at")


class BenchmarkBrief(record_fields(BenchmarkRecord, name="BenchmarkBriefFields", include=_BRIEF)):
    """A benchmark as the index lists it: its state and shape, without its report."""

    status: JobStatusName
    controllers: list[str]
    scenarios: list[str]
    optimizers: list[str]
    seeds: int
    budget: int


class BenchmarkPage(BaseModel):
    items: list[BenchmarkBrief]
    total: int
    limit: int
    offset: int


class BenchmarkEstimate(BaseModel):
    """What a benchmark spec will cost (wmrlab.benchmark.cost.benchmark_cost), measured on this server."""

    tunings: int
    simulations: int
    steps: int = Field(description="Simulated RK4 steps in all")
    cpu_seconds: float = Field(description="Estimated CPU seconds: simulations and optimizers, timed here")
    cores: int = Field(description="Cores of this server's process")
    max_steps: float = Field(description="This service's limit of simulated steps per benchmark")
    per_scenario: list[dict[str, Any]]
    per_optimizer: list[dict[str, Any]]


class BenchmarkChoices(BaseModel):
    """What a benchmark form offers: controllers, the shipped suites' scenarios, the scenario presets and the
    optimizers, each by the name a spec uses."""

    controllers: list[dict[str, str]]
    default_controllers: list[str]
    suites: dict[str, list[str]]
    presets: list[dict[str, str | None]]
    optimizers: list[str]
