"""The `[robot]` (nominal model) and `[plant]` (simulated robot, if it differs) tables of a scenario."""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field, model_validator

from wmrlab.core.robot import RobotParams
from wmrlab.scenario.engine import PlantEngineFields
from wmrlab.scenario.errors import field_error

_DEFAULT = RobotParams()


class RobotSpec(BaseModel):
    """Robot parameters (Table 3.1) [kg, kg·m², m, N·m]."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True, strict=True)

    mass: float = Field(_DEFAULT.mass, gt=0, le=1e4)
    inertia: float = Field(_DEFAULT.inertia, gt=0, le=1e4)
    wheel_radius: float = Field(_DEFAULT.wheel_radius, gt=0, le=10)
    half_track: float = Field(_DEFAULT.half_track, gt=0, le=10)
    com_offset: float = Field(_DEFAULT.com_offset, ge=-10, le=10)
    torque_limit: float | None = Field(None, gt=0, le=1e5)

    @model_validator(mode="after")
    def _positive_inertia_about_axle(self):
        # Appendix A1: H̄₂₂ = I − m_t d² must stay positive
        if self.inertia <= self.mass * self.com_offset**2:
            limit = self.mass * self.com_offset**2
            raise field_error("inertia", self.inertia,
                              f"must exceed mass·com_offset² = {limit:g} (I − m_t d² must be positive)")
        return self

    def build(self) -> RobotParams:
        return RobotParams(**self.model_dump())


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

    def over(self, nominal: RobotSpec) -> RobotSpec:
        """The plant: `nominal` with this table's values put in (validated as a whole robot)."""
        values = nominal.model_dump()
        values.update({k: v for k, v in self.model_dump(include=set(type(nominal).model_fields)).items()
                       if v is not None})
        return RobotSpec(**values)
