"""An independent twin of sampled-data control (zero-order hold, delay, discrete PID/NPID states, encoders,
pose noise), the plant integrated between samples by scipy's DOP853 under the held command.

It shares with the compiled loop only the parameter records, the noise table and `reference_ode.ClosedLoop`'s
controller (written apart from the kernel); the sampling, the discrete states, the queue, the encoders and the
plant (torques, or DC motors, solved from H̄ ẇ + C̄ w = Ē τ) are written again here from the realism
interpretation. Slow; it exists to check `realistic_kernel`.
"""

from __future__ import annotations

import math
from collections import deque

import numpy as np
from scipy.integrate import solve_ivp

from tests.oracles.reference_ode import ClosedLoop
from tests.oracles.wheel_terms import accelerations
from wmrlab.core.robot import reduced_matrices
from wmrlab.core.setup import SimulationSetup
from wmrlab.core.simulate import noise_table

# Plant state: x, y, θ, v, ω, i_R, i_L, φ_R, φ_L.
_N_PLANT = 9


def _plant_rates(setup: SimulationSetup, t: float, s: np.ndarray, command: np.ndarray) -> np.ndarray:
    p, a = setup.plant_params, setup.actuator
    theta, v, omega = s[2], s[3], s[4]
    speeds = np.array([v + p.half_track * omega, v - p.half_track * omega]) / p.wheel_radius
    if a.is_motor:
        current = s[5:7]
        current_dot = (command - a.resistance * current - a.back_emf_constant * a.gear_ratio * speeds) / a.inductance
        tau = a.gear_ratio * a.torque_constant * current
    else:
        current_dot, tau = np.zeros(2), command
    tau = tau + setup.disturbance.amplitude * math.sin(setup.disturbance.frequency * t)
    w_dot = accelerations(p, reduced_matrices(p, theta, v, omega, setup.dynamics), v, omega, tau)
    pose_dot = [v * math.cos(theta) - p.com_offset * omega * math.sin(theta),
                v * math.sin(theta) + p.com_offset * omega * math.cos(theta), omega]
    return np.concatenate([pose_dot, w_dot, current_dot, speeds])


def simulate_sampled_reference(setup: SimulationSetup, rtol: float = 1e-11, atol: float = 1e-12) -> dict:
    """The true state at every controller sample t_k (rows), with the applied commands and measured v, ω."""
    loop = ClosedLoop(setup)
    control, sensors, a = setup.control, setup.sensors, setup.actuator
    period = control.period
    samples = setup.steps // control.steps_per_sample(setup.dt)
    noise = noise_table(setup)
    nominal, plant = setup.robot, setup.plant_params
    n_filter = setup.derivative_filter
    s = np.zeros(_N_PLANT)
    s[:3], s[3:5] = setup.initial_pose, setup.initial_velocity
    z, f = np.zeros(2), np.zeros(2)
    queue: deque = deque()
    previous = np.zeros(2)
    states, applied, measured = [], [], []
    for k in range(samples + 1):
        pose = s[:3] + (noise[k] if sensors.pose_noise is not None else 0.0)
        if sensors.encoder_ticks is not None:
            tick = 2.0 * math.pi / sensors.encoder_ticks
            reading = tick * np.floor(s[7:9] / tick)
            speeds = (reading - previous) / period if k > 0 else np.zeros(2)
            previous = reading
            v_m = nominal.wheel_radius * (speeds[0] + speeds[1]) / 2.0
            w_m = nominal.wheel_radius * (speeds[0] - speeds[1]) / (2.0 * nominal.half_track)
        else:
            v_m, w_m = s[3], s[4]
            speeds = np.array([v_m + plant.half_track * w_m, v_m - plant.half_track * w_m]) / plant.wheel_radius
        state = np.concatenate([pose, [v_m, w_m], z, f])
        e = loop.control(k * period, state)["e_c"]
        f = (f + n_filter * period * e) / (1.0 + n_filter * period)  # backward-Euler derivative filter
        out = loop.control(k * period, np.concatenate([pose, [v_m, w_m], z, f]))
        z = z + period * out["controller_rates"][:2]  # forward-Euler integrator, after the output (BSC: none)
        command = out["tau"]
        if a.is_motor:
            current = np.clip(command / (a.gear_ratio * a.torque_constant), -a.current_limit, a.current_limit)
            command = np.clip(a.resistance * current + a.back_emf_constant * a.gear_ratio * speeds,
                              -a.voltage_limit, a.voltage_limit)
        queue.append(command)
        held = queue.popleft() if len(queue) > control.delay else np.zeros(2)
        states.append(s.copy())
        applied.append(held)
        measured.append((v_m, w_m))
        if k == samples:
            break
        solution = solve_ivp(lambda t, y: _plant_rates(setup, t, y, held), (k * period, (k + 1) * period), s,
                             method="DOP853", rtol=rtol, atol=atol)
        s = solution.y[:, -1]
    return {"t": np.arange(samples + 1) * period, "state": np.array(states), "applied": np.array(applied),
            "measured": np.array(measured)}
