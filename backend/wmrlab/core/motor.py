"""The wheel actuators: ideal torque sources (the thesis), DC motors with a current- and voltage-limited drive, or
velocity servos (a drive with its own speed loop, commanded in wheel speeds).

A DC motor per wheel follows eqs. 3.92–3.95 with the load on the wheel side of a gear N_g:
L_a di/dt = u − R_a i − k_b ω_m, ω_m = N_g φ̇, wheel torque τ = N_g k_m i. The rotor's inertia reflected
through the gear and the gear's friction are the robot's `wheel_inertia` and `wheel_friction`
(`wmrlab.core.robot`).
The drive turns a wheel-torque command into a voltage by the static inverse with limits:
i_c = clip(τ_c/(N_g k_m), ±I_max), u = clip(R_a i_c + k_b N_g φ̂, ±V_max) (realism interpretation 3.3).

A velocity servo (a Dynamixel's velocity mode) takes wheel-speed setpoints, clipped to ±`speed_limit`, and
closes its own loop: each wheel's speed follows its setpoint as a first-order lag of `speed_time_constant` T_v,
dφ̇/dt = (φ̇* − φ̇)/T_v, for as long as the torque that takes on the robot stays within ±`servo_torque_limit`
(the servo's loop is modelled by the torques that give that response on the simulated robot, clipped).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

from wmrlab.errors import SpecError

ACTUATOR_TYPES = ("ideal", "dc_motor", "velocity_servo")
_DC_FIELDS = ("resistance", "inductance", "torque_constant", "back_emf_constant", "gear_ratio", "voltage_limit",
              "current_limit")
SERVO_FIELDS = ("speed_time_constant", "speed_limit", "servo_torque_limit")

# Table 3.1's motor; its τ_max fixes the gear ratio the thesis does not give.
THESIS_TORQUE_LIMIT = 20.45  # N·m
THESIS_TORQUE_CONSTANT = 0.2247  # N·m/A
THESIS_CURRENT_LIMIT = 4.0  # A
THESIS_GEAR_RATIO = THESIS_TORQUE_LIMIT / (THESIS_TORQUE_CONSTANT * THESIS_CURRENT_LIMIT)  # ≈ 22.75

# RK4 resolves the electrical time constant L_a/R_a when dt·R_a/L_a stays at or below this.
MAX_ELECTRICAL_STEP = 2.5


@dataclass(frozen=True)
class Actuator:
    """`ideal`: the held, saturated torque command is the wheel torque. `dc_motor`: the parameters below.

    Defaults are Table 3.1's (the thesis prints k_b = 0.02 V·s/rad beside k_m = 0.2247 N·m/A although in SI
    units they should be equal; the printed values are kept). The thesis gives no gear ratio: the default
    τ_max/(k_m I_max) = 20.45/(0.2247·4) ≈ 22.75 makes Table 3.1's current limit give its τ_max = 20.45 N·m.
    """

    type: str = "ideal"
    resistance: float = 6.0  # R_a [Ω]
    inductance: float = 0.01  # L_a [H]
    torque_constant: float = THESIS_TORQUE_CONSTANT  # k_m [N·m/A]
    back_emf_constant: float = 0.02  # k_b [V·s/rad]
    gear_ratio: float = THESIS_GEAR_RATIO  # N_g
    voltage_limit: float = 24.0  # V_max [V]
    current_limit: float = THESIS_CURRENT_LIMIT  # I_max [A]
    # velocity_servo: T_v [s], |φ̇*| limit [rad/s], |τ| limit [N·m]; assumed for the thesis robot (Table 3.1's τ_max)
    speed_time_constant: float = 0.05
    speed_limit: float = 20.0
    servo_torque_limit: float = THESIS_TORQUE_LIMIT

    def __post_init__(self):
        if self.type not in ACTUATOR_TYPES:
            raise SpecError("actuator.type", self.type, f"allowed: {', '.join(ACTUATOR_TYPES)}")
        for name in _DC_FIELDS + SERVO_FIELDS:
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and value > 0 and value < float("inf")):
                raise SpecError(f"actuator.{name}", value, "allowed: a finite number > 0")

    @property
    def is_motor(self) -> bool:
        return self.type == "dc_motor"

    @property
    def is_servo(self) -> bool:
        """A velocity servo: commanded in wheel speeds."""
        return self.type == "velocity_servo"

    @property
    def time_constant(self) -> float:
        """L_a/R_a [s]."""
        return self.inductance / self.resistance

    @property
    def stall_torque(self) -> float:
        """Wheel torque at the current limit, N_g k_m I_max [N·m]."""
        return self.gear_ratio * self.torque_constant * self.current_limit

    def check_step(self, dt: float) -> None:
        """Refuse a dt that RK4 cannot resolve the electrical time constant with (interpretation 3.6)."""
        if self.is_motor and dt * self.resistance / self.inductance > MAX_ELECTRICAL_STEP:
            largest = MAX_ELECTRICAL_STEP * self.time_constant
            raise SpecError("dt", dt, f"the motor's L_a/R_a = {self.time_constant:.3g} s needs "
                                      f"dt <= {largest:.3g} s (dt·R_a/L_a <= {MAX_ELECTRICAL_STEP:g})")
        if self.is_servo and dt > MAX_ELECTRICAL_STEP * self.speed_time_constant:
            raise SpecError("dt", dt, f"the servo's T_v = {self.speed_time_constant:.3g} s needs dt <= "
                                      f"{MAX_ELECTRICAL_STEP * self.speed_time_constant:.3g} s")

    def as_dict(self) -> dict:
        """The type and its own parameters (a DC motor's, or a servo's)."""
        own = SERVO_FIELDS if self.is_servo else _DC_FIELDS
        return {k: v for k, v in asdict(self).items() if k == "type" or k in own}


IDEAL = Actuator()
