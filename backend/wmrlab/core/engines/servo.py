"""The realism layer's velocity servo between the held wheel-speed setpoints and the torque on an engine's
wheel joint.

The same law as wmrlab's own realistic loop (`realistic_kernel._setpoints`, `_servo_torques`, called here from
the controller's compiled module): the setpoints are (v_c ± L ω_c)/r within ±the speed limit, and the servo
applies the torques that give each wheel dφ̇/dt = (φ̇* − φ̇)/T_v on the simulated robot (its inverse dynamics,
the wheels and the gear friction included), within ±the servo's torque limit. The wheel speeds φ̇ are the
engine's wheel joints' at the step's start, not speeds derived from the chassis's v and ω.

Held over one engine step h, that torque moves φ̇ by h (φ̇* − φ̇)/T; with T = h/(1 − e^{−h/T_v}) the step
moves it by (1 − e^{−h/T_v})(φ̇* − φ̇), the lag's own step: a held setpoint is followed as the first-order lag
at every step (as long as the torque stays within its limit), at any h the realistic loop admits.
"""

from __future__ import annotations

import math

import numpy as np

from wmrlab.core import realistic_kernel
from wmrlab.core.robot import RobotParams


def step_time_constant(time_constant: float, h: float) -> float:
    """The time constant T whose explicit step of h is the lag T_v's exact step: h/(1 − e^{−h/T_v})."""
    return -h / math.expm1(-h / time_constant)


class WheelServo:
    """The two wheels' speed loops (right, left) of `loop` (the controller's compiled module), stepped at
    `h`."""

    def __init__(self, loop, P: np.ndarray, R: np.ndarray, plant: RobotParams, h: float):
        self._setpoints, self._torques = loop._setpoints, loop._servo_torques
        self.P, self.R = P, R.copy()
        self.R[realistic_kernel.R_SERVO_TIME] = step_time_constant(R[realistic_kernel.R_SERVO_TIME], h)
        self.limit = float(R[realistic_kernel.R_SERVO_TORQUE])
        self.wheel_radius, self.half_track = plant.wheel_radius, plant.half_track

    def setpoints(self, vc: float, wc: float) -> tuple[float, float]:
        """φ̇*_R, φ̇*_L for the kinematic law's (v_c, ω_c)."""
        return self._setpoints(vc, wc, self.P, self.R)

    def torques(self, setpoints, wheel_speeds) -> tuple[float, float]:
        """τ_R, τ_L of the speed loops at the wheels' speeds (φ̇_R, φ̇_L) towards the held setpoints."""
        (speed_r, speed_l), r, half_track = wheel_speeds, self.wheel_radius, self.half_track
        v, w = 0.5 * r * (speed_r + speed_l), 0.5 * r * (speed_r - speed_l) / half_track  # → φ̇_R, φ̇_L again
        return self._torques(setpoints[0], setpoints[1], v, w, self.P, self.R)
