"""The `[control]`, `[sensors]` and `[actuator]` tables of a scenario: the robot as it is built.

Each is off by default (continuous control, exact measurement, ideal torque sources), and a scenario without
them is normalised and hashed exactly as before they existed.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, Strict, field_validator, model_serializer

from wmrlab.core.control_rate import SampledControl
from wmrlab.core.motor import IDEAL, Actuator
from wmrlab.core.sensors import Sensors

_MOTOR = IDEAL  # Table 3.1's motor parameters are the actuator's defaults
PoseNoise = Annotated[tuple[float, float, float], Strict(False)]


class _Table(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True, strict=True)


class ControlSpec(_Table):
    """rate [Hz] of the controller (none: continuous, as the thesis); delay [samples] of its command."""

    rate: float | None = Field(None, gt=0, le=1e5)
    delay: int = Field(0, ge=0, le=1000)

    def build(self) -> SampledControl:
        return SampledControl(self.rate, self.delay)


class SensorsSpec(_Table):
    """encoder_ticks per wheel revolution; pose_noise = [σ_x m, σ_y m, σ_θ rad] drawn from the scenario's seed."""

    encoder_ticks: int | None = Field(None, ge=1, le=10_000_000)
    pose_noise: PoseNoise | None = None

    @field_validator("pose_noise", mode="before")
    @classmethod
    def _shape(cls, value):
        if value is not None and (not isinstance(value, (list, tuple)) or len(value) != 3):
            raise ValueError("allowed: 3 numbers [sigma_x m, sigma_y m, sigma_theta rad]")
        return value

    @field_validator("pose_noise")
    @classmethod
    def _non_negative(cls, value):
        if value is not None and any(not 0 <= s <= 100 for s in value):
            raise ValueError("every standard deviation must lie within [0, 100]")
        return value

    def build(self) -> Sensors:
        return Sensors(self.encoder_ticks, self.pose_noise)


class ActuatorSpec(_Table):
    """`ideal` (the thesis), `dc_motor` or `velocity_servo` per wheel; the motor's defaults are Table 3.1's [Ω, H,
    N·m/A, V·s/rad, −, V, A]; the gear ratio's default τ_max/(k_m I_max) ≈ 22.75 gives Table 3.1's τ_max. A
    velocity servo has a speed loop of time constant T_v [s], a speed limit [rad/s] and a torque limit [N·m]
    (a robot preset's servo, else assumed values); a table holds only its type's parameters when stored."""

    type: Literal["ideal", "dc_motor", "velocity_servo"] = "ideal"
    resistance: float = Field(_MOTOR.resistance, gt=0, le=1e4)
    inductance: float = Field(_MOTOR.inductance, gt=0, le=1e3)
    torque_constant: float = Field(_MOTOR.torque_constant, gt=0, le=1e3)
    back_emf_constant: float = Field(_MOTOR.back_emf_constant, gt=0, le=1e3)
    gear_ratio: float = Field(_MOTOR.gear_ratio, gt=0, le=1e5)
    voltage_limit: float = Field(_MOTOR.voltage_limit, gt=0, le=1e5)
    current_limit: float = Field(_MOTOR.current_limit, gt=0, le=1e5)
    speed_time_constant: float = Field(_MOTOR.speed_time_constant, gt=0, le=10)
    speed_limit: float = Field(_MOTOR.speed_limit, gt=0, le=1e4)
    servo_torque_limit: float = Field(_MOTOR.servo_torque_limit, gt=0, le=1e5)

    @model_serializer(mode="wrap")
    def _own_parameters(self, handler):
        """The type and its own parameters: a servo's without a motor's and the other way round, so that a
        scenario without a servo is normalised and hashed as before servos existed."""
        return Actuator(**handler(self)).as_dict()

    def build(self) -> Actuator:
        return Actuator(**self.model_dump())


DEFAULT_TABLES = {"control": ControlSpec(), "sensors": SensorsSpec(), "actuator": ActuatorSpec()}
