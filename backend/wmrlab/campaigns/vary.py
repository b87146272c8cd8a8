"""The `[vary]` table of a campaign: which quantities vary and how, keyed as in a scenario file.

    [vary.disturbance.amplitude]     # τ_d amplitude [N·m]
    linspace = [0, 12, 25]
    [vary.initial_pose.x]            # m
    uniform = [-1.0, 1.0]
    [vary.plant.mass]                # the simulated robot's mass; the controller keeps the nominal 120 kg
    within_percent = 10
    [vary.control.rate]              # the sampled controller's rate [Hz]; 1/rate a whole multiple of dt
    values = [50, 100, 200]
    [vary.plant.engine]              # the physics engine of the plant: the whole sweep in both
    values = ["wmrlab", "mujoco"]
"""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, model_validator

from wmrlab.campaigns.axes import AxisSpec, EngineAxisSpec
from wmrlab.campaigns.quantities import ORDER

_CONFIG = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True, strict=True)


class DisturbanceAxes(BaseModel):
    model_config = _CONFIG

    amplitude: AxisSpec | None = None
    frequency: AxisSpec | None = None


class PoseAxes(BaseModel):
    model_config = _CONFIG

    x: AxisSpec | None = None
    y: AxisSpec | None = None
    theta: AxisSpec | None = None


class PlantAxes(BaseModel):
    model_config = _CONFIG

    mass: AxisSpec | None = None
    inertia: AxisSpec | None = None
    com_offset: AxisSpec | None = None
    wheel_radius: AxisSpec | None = None
    half_track: AxisSpec | None = None
    torque_limit: AxisSpec | None = None
    engine: EngineAxisSpec | None = None


class ControlAxes(BaseModel):
    model_config = _CONFIG

    rate: AxisSpec | None = None


class VarySpec(BaseModel):
    model_config = _CONFIG

    disturbance: DisturbanceAxes | None = None
    initial_pose: PoseAxes | None = None
    plant: PlantAxes | None = None
    control: ControlAxes | None = None

    @model_validator(mode="after")
    def _something_varies(self):
        if not self.axes():
            raise ValueError("vary at least one quantity: " + ", ".join(ORDER))
        return self

    def axes(self) -> dict[str, AxisSpec]:
        """Every varied quantity with its axis, in the fixed order `quantities.ORDER`."""
        found = {}
        for name in ORDER:
            group, key = name.split(".")
            table = getattr(self, group)
            axis = getattr(table, key) if table is not None else None
            if axis is not None:
                found[name] = axis
        return found

    def grid_axes(self) -> dict[str, AxisSpec]:
        return {name: axis for name, axis in self.axes().items() if axis.kind == "grid"}

    def random_axes(self) -> dict[str, AxisSpec]:
        return {name: axis for name, axis in self.axes().items() if axis.kind == "random"}
