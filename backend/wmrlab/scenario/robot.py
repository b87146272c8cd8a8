"""The `[robot]` (nominal model) and `[plant]` (simulated robot, if it differs) tables of a scenario.

`wheel_inertia`, `wheel_friction` and `friction_smoothing` are left out of a table's dump while they keep
their defaults, so that a scenario without them is normalised and hashed exactly as before they existed.
"""

from __future__ import annotations

from typing import Annotated

from pydantic import BaseModel, ConfigDict, Field, Strict, field_validator, model_serializer, model_validator

from wmrlab.core.robot import RobotParams
from wmrlab.scenario.engine import PlantEngineFields
from wmrlab.scenario.errors import field_error

_DEFAULT = RobotParams()
MAX_FRICTION = 1e5  # N·m, N·m·s/rad
# [coulomb N·m, viscous N·m·s/rad]; a list in TOML and JSON
Friction = Annotated[tuple[float, float], Strict(False)]
_WHEEL_DEFAULTS = {"wheel_inertia": _DEFAULT.wheel_inertia, "wheel_friction": _DEFAULT.wheel_friction,
                   "friction_smoothing": _DEFAULT.friction_smoothing}


def _check_friction(value):
    if value is None:
        return value
    if any(not 0 <= part <= MAX_FRICTION for part in value):
        raise ValueError(f"allowed: [coulomb N·m, viscous N·m·s/rad], each within 0 … {MAX_FRICTION:g}")
    return value


def _shape_friction(value):
    if value is not None and (not isinstance(value, (list, tuple)) or len(value) != 2):
        raise ValueError("allowed: 2 numbers [coulomb N·m, viscous N·m·s/rad]")
    return value


class RobotSpec(BaseModel):
    """Robot parameters (Table 3.1) [kg, kg·m², m, N·m]."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True, strict=True)

    mass: float = Field(_DEFAULT.mass, gt=0, le=1e4)
    inertia: float = Field(_DEFAULT.inertia, gt=0, le=1e4)
    wheel_radius: float = Field(_DEFAULT.wheel_radius, gt=0, le=10)
    half_track: float = Field(_DEFAULT.half_track, gt=0, le=10)
    com_offset: float = Field(_DEFAULT.com_offset, ge=-10, le=10)
    torque_limit: float | None = Field(None, gt=0, le=1e5)
    wheel_inertia: float = Field(_DEFAULT.wheel_inertia, ge=0, le=1e4)
    wheel_friction: Friction = _DEFAULT.wheel_friction
    friction_smoothing: float = Field(_DEFAULT.friction_smoothing, gt=0, le=1e3)

    _friction_shape = field_validator("wheel_friction", mode="before")(_shape_friction)
    _friction_range = field_validator("wheel_friction")(_check_friction)

    @model_serializer(mode="wrap")
    def _without_default_wheels(self, handler):
        data = handler(self)
        for name, default in _WHEEL_DEFAULTS.items():
            if tuple(data[name]) == default if name == "wheel_friction" else data[name] == default:
                del data[name]
        return data

    @model_validator(mode="after")
    def _positive_inertia_about_axle(self):
        # Appendix A1: H̄₂₂ = I − m_t d² must stay positive
        if self.inertia <= self.mass * self.com_offset**2:
            limit = self.mass * self.com_offset**2
            raise field_error("inertia", self.inertia,
                              f"must exceed mass·com_offset² = {limit:g} (I − m_t d² must be positive)")
        return self

    def build(self) -> RobotParams:
        values = {name: getattr(self, name) for name in type(self).model_fields}
        values["wheel_friction"] = tuple(float(part) for part in self.wheel_friction)
        return RobotParams(**values)


class PlantSpec(PlantEngineFields):
    """Parameters of the simulated robot where they differ from the controller's nominal `[robot]`, and the
    engine that simulates it (`wmrlab.scenario.engine`)."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True, strict=True)

    mass: float | None = Field(None, gt=0, le=1e4)
    inertia: float | None = Field(None, gt=0, le=1e4)
    wheel_radius: float | None = Field(None, gt=0, le=10)
    half_track: float | None = Field(None, gt=0, le=10)
    com_offset: float | None = Field(None, ge=-10, le=10)
    torque_limit: float | None = Field(None, gt=0, le=1e5)
    wheel_inertia: float | None = Field(None, ge=0, le=1e4)
    wheel_friction: Friction | None = None
    friction_smoothing: float | None = Field(None, gt=0, le=1e3)

    _friction_shape = field_validator("wheel_friction", mode="before")(_shape_friction)
    _friction_range = field_validator("wheel_friction")(_check_friction)

    def over(self, nominal: RobotSpec) -> RobotSpec:
        """The plant: `nominal` with this table's values put in (validated as a whole robot)."""
        values = {name: getattr(nominal, name) for name in type(nominal).model_fields}
        values.update({k: getattr(self, k) for k in type(nominal).model_fields if getattr(self, k) is not None})
        return RobotSpec(**values)
