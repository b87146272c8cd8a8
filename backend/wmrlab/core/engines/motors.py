"""The realism layer's DC motors between a held wheel-torque command and the torque on an engine's wheel joint.

The same motor and drive as wmrlab's own realistic loop (`wmrlab.core.motor`, `realistic_kernel._drive`): the
drive turns a torque command into a voltage, i_c = clip(τ_c/(N_g k_m), ±I_max), u = clip(R_a i_c + k_b N_g φ̂,
±V_max); the armature follows L_a di/dt = u − R_a i − k_b N_g φ̇ and the wheel gets τ = N_g k_m i. Over one
engine step h the wheel speed φ̇ is the joint's at the step's start, and the current is integrated exactly for
it: i(h) = i_∞ + (i − i_∞) e^{−h/τ_e} with i_∞ = (u − k_b N_g φ̇)/R_a and τ_e = L_a/R_a, stable at any h. The
joint gets the torque of the current's mean over the step, so that the charge the motor delivers is the one
the exact solution delivers.

The back-EMF's steady share of that torque, −B φ̇ with B = N_g² k_m k_b/R_a, is stiff for a wheel of small
inertia (B/J_w of 10⁴ 1/s and more): read at the step's start it would make the step explode. It is therefore
the joint's damping, which MuJoCo's integrators take implicitly (at the step's end speed), and the command
carries the rest, N_g k_m i + B φ̇.
"""

from __future__ import annotations

import math

from wmrlab.core.motor import Actuator


def drive(actuator: Actuator, tau_c: float, wheel_speed: float) -> tuple[float, bool, bool]:
    """(u, whether the current limit clipped, whether the voltage limit clipped) for torque command `tau_c`
    on a wheel turning at `wheel_speed` as measured (interpretation 3.3)."""
    gear, i_max, u_max = actuator.gear_ratio, actuator.current_limit, actuator.voltage_limit
    i_c = tau_c / (gear * actuator.torque_constant)
    current_limited = abs(i_c) > i_max
    i_c = min(max(i_c, -i_max), i_max)
    u = actuator.resistance * i_c + actuator.back_emf_constant * gear * wheel_speed
    voltage_limited = abs(u) > u_max
    return min(max(u, -u_max), u_max), current_limited, voltage_limited


class WheelMotors:
    """The armature currents of the two wheels' motors (right, left), stepped at the engine's step `h`."""

    def __init__(self, actuator: Actuator, h: float):
        self.actuator = actuator
        self.torque_per_amp = actuator.gear_ratio * actuator.torque_constant  # N_g k_m
        self.emf_per_speed = actuator.back_emf_constant * actuator.gear_ratio  # k_b N_g
        self.damping = self.torque_per_amp * self.emf_per_speed / actuator.resistance  # B [N·m·s/rad]
        steps = h / actuator.time_constant
        self.decay = math.exp(-steps)
        self.mean_of_transient = -math.expm1(-steps) / steps  # (1 − e^{−h/τ_e}) τ_e/h
        self.currents = [0.0, 0.0]

    def wheel_torques(self) -> tuple[float, float]:
        """N_g k_m i of each wheel now."""
        return self.torque_per_amp * self.currents[0], self.torque_per_amp * self.currents[1]

    def step(self, wheel: int, voltage: float, wheel_speed: float) -> float:
        """Advance wheel `wheel`'s current by one step under `voltage` at `wheel_speed`; the joint's command:
        the wheel torque of the current's mean over the step plus B φ̇, which the joint's damping B takes back."""
        target = (voltage - self.emf_per_speed * wheel_speed) / self.actuator.resistance
        transient = self.currents[wheel] - target
        self.currents[wheel] = target + transient * self.decay
        mean = target + transient * self.mean_of_transient
        return self.torque_per_amp * mean + self.damping * wheel_speed
