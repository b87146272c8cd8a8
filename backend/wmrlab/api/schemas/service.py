"""Response bodies of /api/health, /api/metrics, /api/presets and /api/thesis."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, Field

from wmrlab.thesis.reproduction import Headline, ReproducedRow


class PluginPublic(BaseModel):
    """A plug-in controller (entry-point group wmrlab.controllers); `reason` when it was refused."""

    name: str
    source: str
    reason: str | None = None


class PluginsPublic(BaseModel):
    loaded: list[PluginPublic]
    refused: list[PluginPublic]


class HealthBrief(BaseModel):
    """What /api/health tells a client without a credential: no path, host name or process id."""

    status: Literal["ok", "degraded"]


class HealthPublic(BaseModel):
    status: Literal["ok", "degraded"]
    database_writable: bool
    database_error: str | None
    version: str
    model_version: str
    database: str
    schema_revision: str | None
    executor: str | None
    dispatcher: str | None
    jobs: dict[str, int]
    plugins: PluginsPublic


class PresetPublic(BaseModel):
    path: str
    kind: Literal["scenario", "tuning"]
    name: str | None
    controller: str | None
    document: dict[str, Any]
    normalised: dict[str, Any]


class ThesisPublic(BaseModel):
    """The thesis's tables reproduced: the rows and headlines of `wmrlab.thesis.reproduce` as they are."""

    rows: list[ReproducedRow]
    headlines: list[Headline]


class MetricDefinitionPublic(BaseModel):
    key: str
    label: str
    unit: str
    definition: str
    ranked: bool = Field(description="lower is better; false for the time of the peak and the settling time")


class MetricsPublic(BaseModel):
    metrics: list[MetricDefinitionPublic]
    lost_tracking_rule: str
    thesis_torque_max: float = Field(description="Table 3.1's τ_m_max [N·m], the default actuator limit")
