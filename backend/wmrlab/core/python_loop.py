"""The simulation of a controller whose law runs in Python (`wmrlab.core.controllers.python_law`).

The same plant, sampling, sensors, drive, servo, delay and hold as `realistic_kernel.run_realistic` — its
compiled `_measured_velocity` (encoders), `_drive` (torque → voltage), `_setpoints` (a velocity servo's wheel
speeds) and `_held_stage` (the rates under the held command, once per RK4 stage) are called from here — with
the controller's `step` called from Python at each control instant (every dt for a continuous setup). On a
velocity servo the law's velocity command `law.command` = (v_c, ω_c) becomes the held wheel-speed setpoints,
and the torques recorded are those the servo applies. The metrics are computed from the recorded series
(`metrics.metrics_from_series`); every sample is recorded, so a run's cost is a Python call per step: such runs
are slower, and their result says so.
"""

from __future__ import annotations

import math
from collections import deque

import numpy as np
from scipy.integrate import trapezoid  # np.trapezoid needs numpy 2; wmrlab allows 1.26

from wmrlab.core import controllers, kernel, realistic_kernel
from wmrlab.core.controllers.python_law import SLOWER_NOTE, velocity_command
from wmrlab.core.metrics import MachineMetrics, metrics_from_series
from wmrlab.core.setup import SimulationSetup
from wmrlab.core.specialise import kernel_for

_TWO_PI = 2.0 * math.pi


def simulate_python(setup: SimulationSetup):
    """One run of `setup`, whose controller has a `python_law`: a `SimulationResult` with the realistic loop's
    channels (the thesis's only, for a setup without realism layers) and a note that it ran in Python."""
    from wmrlab.core.simulate import SimulationResult, noise_table, realism_vector, reference_table
    from wmrlab.core.simulate import kernel_parameters

    controller = controllers.get(setup.controller)
    law = controller.python_law(setup)
    law.reset()
    loop = kernel_for(controller)
    held, drive, measured, setpoints = loop._held_stage, loop._drive, loop._measured_velocity, loop._setpoints
    n, dt = setup.steps, setup.dt
    ref = reference_table(setup.trajectory, dt, n)
    P, R = kernel_parameters(setup), realism_vector(setup)
    control, sensors = setup.control, setup.sensors
    per_sample = control.steps_per_sample(dt) if control.sampled else 1
    delay, period = control.delay, per_sample * dt
    noise = noise_table(setup) if sensors.pose_noise is not None else None
    motor, servo = setup.actuator.is_motor, setup.actuator.is_servo
    needs_command = ("actuator.type", setup.actuator.type, "ideal, dc_motor") if servo else None
    limit, servo_limit = float(P[kernel.P_TORQUE_LIMIT]), float(R[realistic_kernel.R_SERVO_TORQUE])

    s = np.zeros(realistic_kernel.N_REALISTIC_STATE)
    s[:3], s[3:5] = setup.initial_pose, setup.initial_velocity
    bound = kernel.divergence_bound(s, ref, P)
    series = np.zeros((n + 1, realistic_kernel.N_REALISTIC_CHANNELS))
    flags = np.zeros((n + 1, 3))  # whether the torque, current, voltage limit clips the applied command
    queue: deque = deque()
    applied = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)  # command r, l; the three flags; the torque command r, l
    read_r = read_l = 0.0
    vc = wc = 0.0
    diverged_at, count = None, 0
    for k in range(n + 1):
        t = k * dt
        x, y, th, v, w = (float(value) for value in s[:5])
        i_r, i_l, p_r, p_l = (float(value) for value in s[9:13])
        if k % per_sample == 0:
            sample = k // per_sample
            x_m, y_m, th_m = x, y, th
            if noise is not None:
                x_m, y_m, th_m = x + noise[sample, 0], y + noise[sample, 1], th + noise[sample, 2]
            v_m, w_m, speed_r, speed_l, read_r, read_l = measured(v, w, p_r, p_l, read_r, read_l, sample, period,
                                                                  P, R)
            row = ref[2 * k]
            tau_r, tau_l = law.step(t, (x_m, y_m, th_m), (v_m, w_m), tuple(float(value) for value in row))
            tau_r, tau_l = min(max(float(tau_r), -limit), limit), min(max(float(tau_l), -limit), limit)
            vc, wc = velocity_command(law, setup.controller, row, needs_command)
            entry = (tau_r, tau_l, 1.0 if abs(tau_r) >= limit or abs(tau_l) >= limit else 0.0, 0.0, 0.0,
                     tau_r, tau_l)
            if servo:  # wheel-speed setpoints; the torque limit is the servo's, seen at every step below
                entry = (*setpoints(vc, wc, P, R), 0.0, 0.0, 0.0, tau_r, tau_l)
            if motor:
                u_r, cur_r, volt_r = drive(tau_r, speed_r, R)
                u_l, cur_l, volt_l = drive(tau_l, speed_l, R)
                entry = (u_r, u_l, entry[2], max(cur_r, cur_l), max(volt_r, volt_l), tau_r, tau_l)
            queue.append(entry)
            if sample >= delay:
                applied = queue.popleft()
        cmd_r, cmd_l = applied[0], applied[1]
        k1, wheel_r, wheel_l = held(x, y, th, v, w, i_r, i_l, cmd_r, cmd_l, t, P, R)
        xr, yr, thr = ref[2 * k, 0], ref[2 * k, 1], ref[2 * k, 2]
        c, sn = math.cos(th), math.sin(th)
        ex, ey = c * (xr - x) + sn * (yr - y), -sn * (xr - x) + c * (yr - y)
        d_th = thr - th
        eth = d_th - _TWO_PI * math.floor((d_th + math.pi) / _TWO_PI)
        ev, ew = vc - v, wc - w
        if not (np.isfinite(s).all() and math.isfinite(wheel_r + wheel_l + ev + ew) and math.hypot(ex, ey) <= bound):
            diverged_at = t
            break
        u_r, u_l = (cmd_r, cmd_l) if motor else (0.0, 0.0)
        tau_cr, tau_cl, torque_limited = applied[5], applied[6], applied[2]
        if servo:  # what the servo applies, against its own limit
            tau_cr, tau_cl = wheel_r, wheel_l
            torque_limited = 1.0 if max(abs(wheel_r), abs(wheel_l)) >= servo_limit else 0.0
        series[k] = (t, x, y, th, xr, yr, thr, v, w, vc, wc, ex, ey, eth, ev, ew, wheel_r, wheel_l, i_r, i_l,
                     u_r, u_l, v_m, w_m, tau_cr, tau_cl)
        flags[k] = (torque_limited, applied[3], applied[4])
        count += 1
        if k == n:
            break
        s = _rk4_held(held, s, k1, cmd_r, cmd_l, t, dt, P, R)
    return SimulationResult(setup=setup, series=_channels(setup, series[:count]),
                            metrics=_metrics(setup, series[:count], flags[:count], diverged_at),
                            channel_names=_channel_names(setup), notes=(f"{setup.controller} {SLOWER_NOTE}",))


def _rk4_held(held, s: np.ndarray, k1, cmd_r: float, cmd_l: float, t: float, dt: float, P, R) -> np.ndarray:
    """The state one classical RK4 step of dt later under the held command (the controller's states still)."""
    def rates(state, at):
        return np.array(held(*(float(value) for value in state[:5]), float(state[9]), float(state[10]), cmd_r, cmd_l,
                             at, P, R)[0])

    h = 0.5 * dt
    k1 = np.array(k1)
    k2 = rates(s + h * k1, t + h)
    k3 = rates(s + h * k2, t + h)
    k4 = rates(s + dt * k3, t + dt)
    return s + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


def _channel_names(setup: SimulationSetup) -> tuple[str, ...]:
    return realistic_kernel.REALISTIC_CHANNELS if setup.realistic else kernel.CHANNELS


def _channels(setup: SimulationSetup, series: np.ndarray) -> np.ndarray:
    return series if setup.realistic else np.ascontiguousarray(series[:, :kernel.N_CHANNELS])


def _metrics(setup: SimulationSetup, series: np.ndarray, flags: np.ndarray, diverged_at: float | None):
    """The tracking metrics from the series; with the realism layers also the machine's (as the loop's)."""
    metrics = metrics_from_series(series[:, :kernel.N_CHANNELS], diverged_at)
    if not setup.realistic:
        return metrics
    col = {name: series[:, i] for i, name in enumerate(realistic_kernel.REALISTIC_CHANNELS)}
    empty = not len(series)
    power = col["u_r"] * col["i_r"] + col["u_l"] * col["i_l"]
    return MachineMetrics(
        **metrics.as_dict(),
        peak_current=0.0 if empty else float(np.max(np.abs([col["i_r"], col["i_l"]]))),
        peak_voltage=0.0 if empty else float(np.max(np.abs([col["u_r"], col["u_l"]]))),
        electrical_energy=float(trapezoid(power, col["t"])),
        torque_limit_time=0.0 if empty else float(flags[:, 0].mean()),
        current_limit_time=0.0 if empty else float(flags[:, 1].mean()),
        voltage_limit_time=0.0 if empty else float(flags[:, 2].mean()))
