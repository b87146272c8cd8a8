"""An independent twin of the continuous controller driving DC motors, integrated by scipy's DOP853.

It shares with the compiled loop only the parameter records and `reference_ode.ClosedLoop`'s controller (itself
written apart from the kernel): the drive's static inverse with its limits, the armature equations 3.92–3.95
and the plant's accelerations (solved from H̄ ẇ + C̄ w = Ē τ with `np.linalg.solve`) are written again here,
and the metrics come from the sampled series. Slow; it exists to check `realistic_kernel` and as a baseline.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import solve_ivp

from tests.oracles.reference_ode import ClosedLoop
from tests.oracles.wheel_terms import accelerations
from wmrlab.core.robot import reduced_matrices
from wmrlab.core.setup import SimulationSetup

# State: the thesis model's nine, then the armature currents i_R, i_L.
_N_STATE = 11


class MotorLoop:
    """ṡ = f(t, s) of robot + continuous controller + drive + DC motors; the recorded signals at a sample."""

    def __init__(self, setup: SimulationSetup):
        if setup.control.sampled or not setup.actuator.is_motor:
            raise ValueError("MotorLoop: continuous control with dc_motor actuators only")
        self.setup = setup
        self.loop = ClosedLoop(setup)
        self.motor = setup.actuator
        self.plant = setup.plant_params

    def wheel_speeds(self, s: np.ndarray) -> np.ndarray:
        """φ̇_R, φ̇_L of the plant."""
        p = self.plant
        return np.array([s[3] + p.half_track * s[4], s[3] - p.half_track * s[4]]) / p.wheel_radius

    def voltages(self, tau_c: np.ndarray, speeds: np.ndarray) -> np.ndarray:
        """Interpretation 3.3: u = clip(R_a clip(τ_c/(N_g k_m), ±I_max) + k_b N_g φ̇, ±V_max)."""
        a = self.motor
        current = np.clip(tau_c / (a.gear_ratio * a.torque_constant), -a.current_limit, a.current_limit)
        return np.clip(a.resistance * current + a.back_emf_constant * a.gear_ratio * speeds,
                       -a.voltage_limit, a.voltage_limit)

    def __call__(self, t: float, s: np.ndarray) -> np.ndarray:
        a, p = self.motor, self.plant
        out = self.loop.control(t, s[:9])
        speeds = self.wheel_speeds(s)
        u = self.voltages(out["tau"], speeds)
        current = s[9:11]
        # eqs. 3.92–3.95: L_a di/dt = u − R_a i − k_b N_g φ̇
        current_dot = (u - a.resistance * current - a.back_emf_constant * a.gear_ratio * speeds) / a.inductance
        disturbance = self.setup.disturbance.amplitude * math.sin(self.setup.disturbance.frequency * t)
        tau = a.gear_ratio * a.torque_constant * current + disturbance
        theta, v, omega = s[2], s[3], s[4]
        w = np.array([v, omega])
        w_dot = accelerations(p, reduced_matrices(p, theta, v, omega, self.setup.dynamics), v, omega, tau)
        S = np.array([[math.cos(theta), -p.com_offset * math.sin(theta)],
                      [math.sin(theta), p.com_offset * math.cos(theta)], [0.0, 1.0]])
        return np.concatenate([S @ w, w_dot, out["controller_rates"], current_dot])


def simulate_motor_reference(setup: SimulationSetup, rtol: float = 1e-10, atol: float = 1e-12) -> dict:
    """Integrate `setup` with DOP853; the state (columns x, y, θ, v, ω, …, i_R, i_L) and the voltages at t_k."""
    loop = MotorLoop(setup)
    t = np.arange(setup.steps + 1) * setup.dt
    s0 = np.zeros(_N_STATE)
    s0[:3] = setup.initial_pose
    s0[3:5] = setup.initial_velocity
    solution = solve_ivp(loop, (0.0, t[-1]), s0, method="DOP853", rtol=rtol, atol=atol, dense_output=True)
    states = solution.sol(t).T
    voltages = np.array([loop.voltages(loop.loop.control(tk, s[:9])["tau"], loop.wheel_speeds(s))
                         for tk, s in zip(t, states)])
    return {"t": t, "state": states, "voltage": voltages}
