"""The realism layers a run was simulated with, as the runs table shows them (continuous, exact, ideal: the
thesis's loop; see wmrlab.scenario.realism)."""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, Field


class RunLayers(BaseModel):
    control_rate: float | None = Field(description="Controller rate [Hz]; null: continuous, as the thesis")
    control_delay: int = Field(description="Command delay [samples]")
    encoder_ticks: int | None = Field(description="Encoder ticks per wheel revolution; null: exact speeds")
    pose_noise: list[float] | None = Field(description="[σ_x m, σ_y m, σ_θ rad] of the measured pose; null: none")
    actuator: str = Field(description='"ideal" (torque sources, the thesis) or "dc_motor"')
    robot_preset: str | None = Field(None, description='The robot preset (robot = "name"); null: a table')
    as_built: bool = Field(False, description="The preset as built: its motors, controller rate and encoders")
    engine: str = Field("wmrlab", description='The plant engine: "wmrlab" (its own equations) or "mujoco"')

    @classmethod
    def of(cls, scenario: dict[str, Any]) -> RunLayers:
        """A normalised scenario leaves out the tables at their defaults (wmrlab.scenario.realism)."""
        control = scenario.get("control") or {}
        sensors = scenario.get("sensors") or {}
        noise = sensors.get("pose_noise")
        return cls(control_rate=control.get("rate"), control_delay=int(control.get("delay") or 0),
                   encoder_ticks=sensors.get("encoder_ticks"), pose_noise=list(noise) if noise else None,
                   actuator=(scenario.get("actuator") or {}).get("type", "ideal"),
                   robot_preset=scenario.get("robot_preset"), as_built=bool(scenario.get("as_built")),
                   engine=(scenario.get("plant") or {}).get("engine") or "wmrlab")
