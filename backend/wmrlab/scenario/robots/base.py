"""A real robot as a preset: its body (Table 3.1's quantities), its motors and drive, its native controller rate
and encoders, with where each number comes from. Checked when loaded."""

from __future__ import annotations

import math
from dataclasses import dataclass

from wmrlab.core.motor import Actuator
from wmrlab.core.robot import RobotParams
from wmrlab.errors import SpecError

# The stall torque N_g k_m I_max and the robot's torque_limit agree within this fraction.
_TORQUE_TOLERANCE = 0.02


@dataclass(frozen=True)
class RobotPreset:
    """`robot` is the body and its torque limit, `motor` a `dc_motor` actuator; `control_rate` [Hz] and
    `encoder_ticks` what the robot's own velocity loop runs at and reads (None: not applicable); `max_speed`
    [m/s] its published top speed; `simulation_model` names the manufacturer's own simulation model (MJCF,
    URDF) and the numbers taken from it, for what the specifications do not publish; `assumed` names the
    numbers that have no source at all; `servo` the drive's velocity mode, for robots whose drives have one."""

    name: str
    label: str
    robot: RobotParams
    motor: Actuator
    control_rate: float | None
    encoder_ticks: int | None
    max_speed: float | None
    source: str
    assumed: tuple[str, ...] = ()
    note: str = ""
    simulation_model: str = ""
    servo: Actuator | None = None  # the drive's velocity mode ([actuator] type = "velocity_servo"), if it has one

    def __post_init__(self):
        check(self)


def check(preset: RobotPreset) -> None:
    """Sanity on load: positive mass and inertia, I > m d², the motor a dc_motor whose stall torque is the
    torque limit and whose drive can push its current limit through the winding at stall."""
    p, a = preset.robot, preset.motor
    field = f"robots.{preset.name}"
    for name in ("mass", "inertia", "wheel_radius", "half_track"):
        if not getattr(p, name) > 0:
            raise SpecError(f"{field}.{name}", getattr(p, name), "must be > 0")
    if not p.inertia > p.mass * p.com_offset**2:
        raise SpecError(f"{field}.inertia", p.inertia, f"must exceed mass·com_offset² = {p.mass * p.com_offset**2:g}")
    if not a.is_motor:
        raise SpecError(f"{field}.motor", a.type, "a preset's motor is a dc_motor")
    if p.torque_limit is not None and abs(a.stall_torque - p.torque_limit) > _TORQUE_TOLERANCE * p.torque_limit:
        raise SpecError(f"{field}.torque_limit", p.torque_limit,
                        f"must match the motor's N_g k_m I_max = {a.stall_torque:.4g} N·m within 2 %")
    if a.current_limit > a.voltage_limit / a.resistance * (1 + 1e-3):
        raise SpecError(f"{field}.current_limit", a.current_limit,
                        f"exceeds V_max/R_a = {a.voltage_limit / a.resistance:.4g} A: unreachable at stall")
    if not p.wheel_inertia >= 0 or not all(part >= 0 for part in p.wheel_friction):
        raise SpecError(f"{field}.wheel_friction", (p.wheel_inertia, p.wheel_friction),
                        "wheel_inertia and both friction coefficients must be >= 0")
    if preset.control_rate is not None and not preset.control_rate > 0:
        raise SpecError(f"{field}.control_rate", preset.control_rate, "must be > 0")


def servo_motor(volts: float, stall_torque: float, stall_current: float, no_load_rpm: float, gear: float,
                time_constant: float = 1e-3) -> Actuator:
    """A geared servo's DC motor from its datasheet figures at one supply voltage (wheel side): R_a = V/I_stall,
    k_m = τ_stall/(I_stall N_g), k_b = V/(ω_no-load N_g), the current limit the stall current, and
    L_a = R_a · `time_constant` (not published)."""
    resistance = volts / stall_current
    no_load = no_load_rpm * 2.0 * math.pi / 60.0  # wheel rad/s
    return Actuator("dc_motor", resistance=resistance, inductance=resistance * time_constant,
                    torque_constant=stall_torque / stall_current / gear, back_emf_constant=volts / no_load / gear,
                    gear_ratio=gear, voltage_limit=volts, current_limit=stall_current)


# The speed loop's time constant of a servo's velocity mode: no datasheet gives it (assumed, and named so).
SERVO_TIME_CONSTANT = 0.05  # s


def velocity_servo(stall_torque: float, no_load_rpm: float, time_constant: float = SERVO_TIME_CONSTANT) -> Actuator:
    """A servo's velocity mode from its datasheet at one supply voltage (wheel side): the speed limit its
    no-load speed, the torque limit its stall torque, the speed loop's time constant `time_constant`."""
    return Actuator("velocity_servo", speed_time_constant=time_constant,
                    speed_limit=no_load_rpm * 2.0 * math.pi / 60.0, servo_torque_limit=stall_torque)
