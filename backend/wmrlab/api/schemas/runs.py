"""Response and update bodies of /api/runs and /api/compare."""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, Field

from wmrlab.api.schemas.common import Strict
from wmrlab.api.schemas.jobs import Tag
from wmrlab.api.schemas.records import record_fields
from wmrlab.api.schemas.run_layers import RunLayers
from wmrlab.core.gains import CONTROLLER_LABELS
from wmrlab.core.limits import LOST_TRACKING_RULE, actuator_torque_limit, exceeds_torque_limit, lost_tracking
from wmrlab.db.records import RunRecord


class RunVerdict(BaseModel):
    """What the run's numbers mean physically (wmrlab.core.limits)."""

    torque_limit: float = Field(description="The actuators' limit on each wheel [N·m]")
    torque_limit_source: str = Field(description='e.g. "Table 3.1 τ_max" or "scenario plant.torque_limit"')
    over_torque_limit: bool | None = Field(description="peak |τ| commanded above the limit (null: unknown)")
    torque_ratio: float | None = Field(description="peak |τ| / limit")
    lost_tracking: bool | None = Field(description=LOST_TRACKING_RULE + " (null: not computed)")

    @classmethod
    def of(cls, run: RunRecord, scenario: dict | None) -> RunVerdict:
        limit = actuator_torque_limit(scenario)
        peak = run.metrics.get("peak_torque")
        return cls(torque_limit=limit.value, torque_limit_source=limit.source,
                   over_torque_limit=exceeds_torque_limit(peak, limit),
                   torque_ratio=None if peak is None else peak / limit.value,
                   lost_tracking=lost_tracking(run.metrics.get("final_epose"), run.diverged))


class RunSummary(record_fields(RunRecord, exclude=("scenario", "provenance", "scenario_id"), descriptions={
        "scenario_hash": "Hash of the controller-independent scenario (shared by its runs)",
        "content_hash": "Hash of scenario + controller + gains + model version (dedupe key)"})):
    """A stored run as the index lists it: its record's fields, its controller's label, its verdict and layers."""

    label: str = Field(description='"BSC", "BSC+PID" or "BSC+NPID"')
    verdict: RunVerdict | None = Field(None, description="Actuator limit and tracking at the end")
    layers: RunLayers | None = Field(None, description="Control rate, sensors and actuator it was simulated with")

    @classmethod
    def of(cls, run: RunRecord) -> RunSummary:
        data = run.as_dict()
        scenario = data.pop("scenario")
        data.pop("provenance"), data.pop("scenario_id")
        verdict = RunVerdict.of(run, scenario) if scenario is not None else None
        layers = RunLayers.of(scenario) if scenario is not None else None
        return cls(**data, label=CONTROLLER_LABELS.get(run.controller, run.controller), verdict=verdict,
                   layers=layers)


class RunPublic(RunSummary):
    scenario: dict[str, Any]
    provenance: dict[str, Any]
    channels: list[str] = Field(description="Channels GET /api/runs/{id}/timeseries serves")

    @classmethod
    def of(cls, run: RunRecord, channels: list[str] | None = None) -> RunPublic:
        return cls(**RunSummary.of(run).model_dump(), scenario=run.scenario, provenance=run.provenance,
                   channels=channels or [])


class RunPage(BaseModel):
    items: list[RunSummary]
    total: int
    limit: int
    offset: int
    sort: str


class RunUpdate(Strict):
    """Only the fields given change; null clears name or notes."""

    name: str | None = Field(None, max_length=200)
    tags: list[Tag] | None = Field(None, max_length=20)
    notes: str | None = Field(None, max_length=10_000)


class ComparisonRow(BaseModel):
    """One run of a comparison: who it is and its value of each compared metric."""

    id: int
    name: str | None
    label: str
    controller: str
    trajectory: str
    initial_pose: list[float]
    gains: dict[str, float]
    values: dict[str, float | None]


class DifferencePublic(BaseModel):
    field: str = Field(description='e.g. "robot.torque_limit", "gains" (thesis, tuned or custom), "gains.kx"')
    values: dict[str, str] = Field(description="run id -> the value as text")


class ComparisonPublic(BaseModel):
    """Rows = runs, columns = metrics; the best run per metric and its reduction of each other run [%]."""

    differences: list[DifferencePublic] = Field(default_factory=list,
                                                description="Only what is not the same in every run")
    labels: dict[str, str] = Field(default_factory=dict, description="run id -> a label made of its differences")

    metrics: list[str]
    runs: list[ComparisonRow]
    best: dict[str, int | None]
    improvement: dict[str, dict[str, float | None]] = Field(
        description="metric -> run id -> (other − best)/other × 100, as in Tables 5.10–5.15")
