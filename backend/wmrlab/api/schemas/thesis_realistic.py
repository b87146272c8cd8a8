"""Response body of /api/thesis/realistic: Tables 5.10–5.15 on the machine (`wmrlab.thesis.realistic`)."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, Field


class RealisticRowPublic(BaseModel):
    table: str
    controller: str
    label: str
    trajectory: str
    initial_pose: list[float]
    scenario: str = Field(description="The scenario file under experiments/thesis/")
    gains: Literal["thesis", "tuned"]
    rms_ex: float = Field(description="m")
    rms_ey: float = Field(description="m")
    rms_eth: float = Field(description="rad")
    rms_epose: float = Field(description="m; of the samples before the divergence when diverged")
    final_epose: float = Field(description="m, the largest e_pose over the last 10 % of the run")
    diverged: bool
    diverged_at: float | None
    lost_tracking: bool
    tracks: bool = Field(description="neither diverged nor lost tracking")
    peak_current: float = Field(description="A")
    peak_voltage: float = Field(description="V")
    electrical_energy: float = Field(description="J, ∫ (u_R i_R + u_L i_L) dt")
    torque_limit_time: float = Field(description="fraction of the samples at τ_max")
    current_limit_time: float = Field(description="fraction of the samples at I_max")
    voltage_limit_time: float = Field(description="fraction of the samples at V_max")


class RealisticPublic(BaseModel):
    """`computing` (HTTP 202) until the runs and tunings are done, then `ready` with the results."""

    status: Literal["computing", "ready"]
    rate: float = Field(description="The controller's rate [Hz]")
    rates: list[float] = Field(description="The rates this page offers")
    rows: list[RealisticRowPublic] = Field(default_factory=list)
    tuned_gains: dict[str, dict[str, float]] = Field(default_factory=dict)
    rankings: dict[str, dict[str, list[str]]] = Field(
        default_factory=dict, description="Per table and gain set: the controllers that track, best e_pose first")
    printed_rankings: dict[str, list[str]] = Field(default_factory=dict, description="By the thesis's printed e_pose")
    holds: dict[str, dict[str, bool | None]] = Field(
        default_factory=dict, description="Per table and gain set: the printed ranking holds on the machine")
