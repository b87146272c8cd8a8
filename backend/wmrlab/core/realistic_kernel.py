"""The compiled loop of the robot as it is built: sampled control, sensors and DC motors (realism interpretation).

It runs instead of `kernel.run` whenever a realism layer is on. Its source (below LOOP_START) is appended to the
kernel's loop in each controller's generated module (`wmrlab.core.specialise`), where `law` is the controller's
control law and `sampled_law` its discrete form (the registry entry's `sampled_law`, else the forward-Euler
fallback `_forward_euler_law` below: the law at the states c_k, then c_{k+1} = c_k + T_s ċ_k). Call it as
`specialise.kernel_for(controller).run_realistic`, or through `simulate` / `simulate_batch`. The state — x, y, θ, v, ω, the continuous controller states z₁, z₂, f₁, f₂, the armature
currents i_R, i_L and the wheel angles φ_R, φ_L — travels as scalars as in `kernel.run` (an array would make
the compiler reload the parameter vectors after every store); the delay queue is the one array, made once per
run, so that nothing is allocated inside the step.

Sampled control (rate > 0): at t_k = k·T_s the controller acts on the measurement (true or sensed) with its
discrete states (backward-Euler derivative filter, forward-Euler integrator after the output) and its command —
wheel torques, or motor voltages — is held from t_{k+delay} for one sample, zero before the first arrives.
Continuous control with DC motors evaluates the controller and the drive at every RK4 stage. A velocity servo
is commanded in wheel speeds, the kinematic law's (v_c ± L ω_c)/r (clipped to its speed limit), and applies the
torques of its own first-order speed loop (`_servo_torques`) at every RK4 stage.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from wmrlab.core import kernel

# Realism vector R.
R_STEPS_PER_SAMPLE, R_DELAY, R_TICK, R_MOTOR = 0, 1, 2, 3  # m = T_s/dt (0: continuous), Δ = 2π/n (0: none)
R_RESISTANCE, R_INDUCTANCE, R_TORQUE_CONSTANT, R_BACK_EMF, R_GEAR, R_VOLTAGE_LIMIT, R_CURRENT_LIMIT = range(4, 11)
R_NOISE = 11  # 1: add row k of the noise table to the pose measured at sample k
R_SERVO_TIME, R_SERVO_SPEED, R_SERVO_TORQUE = 12, 13, 14  # velocity servo: T_v [s], |φ̇*| [rad/s], |τ| [N·m]
R_SIZE = 15
# R[R_MOTOR]: the actuator
DRIVE_IDEAL, DRIVE_MOTOR, DRIVE_SERVO = 0.0, 1.0, 2.0

# Initial state vector: the kernel's nine, the armature currents i_R, i_L and the wheel angles φ_R, φ_L.
N_REALISTIC_STATE = 13
S_CURRENT, S_ANGLE = 9, 11

# Channels beyond `kernel.CHANNELS`: armature currents, motor voltages, the measured velocities and the torque
# commands being applied (held, saturated). tau_r/tau_l are then the torques at the wheels (N_g k_m i).
EXTRA_CHANNELS = ("i_r", "i_l", "u_r", "u_l", "v_m", "omega_m", "tau_c_r", "tau_c_l")
REALISTIC_CHANNELS = kernel.CHANNELS + EXTRA_CHANNELS
N_REALISTIC_CHANNELS = len(REALISTIC_CHANNELS)

# Metrics beyond `kernel.M_NAMES`: peak |i| [A], peak |u| [V], ∫ Σ u_j i_j dt [J], fraction of the samples
# at which the torque, current or voltage limit clips the command being applied.
EXTRA_METRICS = ("peak_current", "peak_voltage", "electrical_energy", "torque_limit_time",
                 "current_limit_time", "voltage_limit_time")
REALISTIC_M_NAMES = kernel.M_NAMES + EXTRA_METRICS
N_REALISTIC_METRICS = len(REALISTIC_M_NAMES)
R_FIRST_EXTRA_METRIC = kernel.N_METRICS

# Delay queue columns: the command sent (torques, or voltages), whether each limit clipped it, the torque command.
Q_TORQUE, Q_CURRENT, Q_VOLTAGE, Q_TAU, Q_SIZE = 2, 3, 4, 5, 7

# ---------------------------------------------------------------------------------------------------------------
# The loop: everything below LOOP_START is appended by `wmrlab.core.specialise` to the kernel's loop source in each
# controller's generated module (where `_control`, `_computed_torque`, `_accelerations`, `law` and
# `sampled_law` are defined).
LOOP_START = "# --- realistic loop source ---"
# --- realistic loop source ---


@njit(inline="always")
def _forward_euler_law(t, x, y, th, v, w, c0, c1, c2, c3, xr, yr, thr, vr, wr, vrd, wrd, G, P, T_s):
    """The discrete form of a law without its own: u_k from the law at the states c_k, c_{k+1} = c_k + T_s ċ_k."""
    u1, u2, vc, wc, d0, d1, d2, d3 = law(t, x, y, th, v, w, c0, c1, c2, c3, xr, yr, thr, vr, wr, vrd, wrd, G, P)
    return u1, u2, vc, wc, c0 + T_s * d0, c1 + T_s * d1, c2 + T_s * d2, c3 + T_s * d3


@njit(inline="always")
def _drive(tau_c, wheel_speed, R):
    """Voltage for a wheel-torque command: i_c = clip(τ_c/(N_g k_m), ±I_max), u = clip(R_a i_c + k_b N_g φ̂, ±V_max).

    Returns (u, 1.0 where the current limit clips else 0.0, the same for the voltage limit) (interpretation 3.3).
    """
    gear, i_max, u_max = R[R_GEAR], R[R_CURRENT_LIMIT], R[R_VOLTAGE_LIMIT]
    i_c = tau_c / (gear * R[R_TORQUE_CONSTANT])
    current_limited = 1.0 if abs(i_c) > i_max else 0.0
    i_c = min(max(i_c, -i_max), i_max)
    u = R[R_RESISTANCE] * i_c + R[R_BACK_EMF] * gear * wheel_speed
    voltage_limited = 1.0 if abs(u) > u_max else 0.0
    return min(max(u, -u_max), u_max), current_limited, voltage_limited


@njit(inline="always")
def _measured_velocity(v, w, p_r, p_l, read_r, read_l, sample, period, P, R):
    """(v_m, ω_m, φ̂_R, φ̂_L, φ̃_R, φ̃_L) at sample number `sample`: the velocity the controller measures, the
    wheel speeds the drive sees and the encoder readings to keep for the next sample. With encoders
    (interpretation 2.2) φ̃ = Δ⌊φ/Δ⌋, φ̂ their backward difference over T_s (0 at the first sample) and
    (v_m, ω_m) from φ̂ with the nominal r, L; without, the true v, ω and wheel speeds (the readings kept)."""
    tick = R[R_TICK]
    if tick > 0.0:
        now_r = tick * math.floor(p_r / tick)
        now_l = tick * math.floor(p_l / tick)
        speed_r = (now_r - read_r) / period if sample > 0 else 0.0
        speed_l = (now_l - read_l) / period if sample > 0 else 0.0
        r, half_track = P[P_NOMINAL + 2], P[P_NOMINAL + 3]
        return (r * (speed_r + speed_l) / 2.0, r * (speed_r - speed_l) / (2.0 * half_track), speed_r, speed_l,
                now_r, now_l)
    r, half_track = P[P_PLANT + 2], P[P_PLANT + 3]
    return v, w, (v + half_track * w) / r, (v - half_track * w) / r, read_r, read_l


@njit(inline="always")
def _setpoints(vc, wc, P, R):
    """A velocity servo's wheel-speed setpoints, (v_c ± L ω_c)/r with the nominal r, L, within ±its speed limit."""
    r, half_track, top = P[P_NOMINAL + 2], P[P_NOMINAL + 3], R[R_SERVO_SPEED]
    return (min(max((vc + half_track * wc) / r, -top), top),
            min(max((vc - half_track * wc) / r, -top), top))


@njit(inline="always")
def _servo_torques(set_r, set_l, v, w, P, R):
    """The wheel torques of a velocity servo's own loop: those that give each wheel dφ̇/dt = (φ̇* − φ̇)/T_v on the
    simulated robot (its inverse dynamics, wheels and gear friction included), within ±the servo's torque limit."""
    m, r, half_track, d = P[P_PLANT], P[P_PLANT + 2], P[P_PLANT + 3], P[P_PLANT + 4]
    speed_r, speed_l = (v + half_track * w) / r, (v - half_track * w) / r
    a_r, a_l = (set_r - speed_r) / R[R_SERVO_TIME], (set_l - speed_l) / R[R_SERVO_TIME]
    u1, u2 = 0.5 * r * (a_r + a_l), 0.5 * r * (a_r - a_l) / half_track  # v̇, ω̇ of those wheel accelerations
    h1, h2 = _inertias(P_PLANT, P_PLANT_WHEEL, P)
    if P[P_DYNAMICS] == 0.0:
        f1, f2 = h1 * u1, h2 * u2
    else:
        f1, f2 = h1 * u1 - m * d * w * w, h2 * u2 + m * d * w * v
    tau_r = 0.5 * r * (f1 + f2 / half_track)
    tau_l = 0.5 * r * (f1 - f2 / half_track)
    if _has_friction(P_PLANT_WHEEL, P):
        tau_r += _gear_friction(speed_r, P_PLANT_WHEEL, P)
        tau_l += _gear_friction(speed_l, P_PLANT_WHEEL, P)
    limit = R[R_SERVO_TORQUE]
    return min(max(tau_r, -limit), limit), min(max(tau_l, -limit), limit)


@njit(inline="always")
def _plant(x, y, th, v, w, i_r, i_l, cmd_r, cmd_l, t, P, R):
    """The plant's rates under the applied command (wheel torques, motor voltages, or a servo's wheel-speed
    setpoints), and the wheel torques (N_g k_m i for motors, the servo's own) without the disturbance:
    ((ẋ, ẏ, θ̇, v̇, ω̇, di_R, di_L, φ̇_R, φ̇_L), τ_R, τ_L)."""
    r, half_track, d = P[P_PLANT + 2], P[P_PLANT + 3], P[P_PLANT + 4]
    speed_r = (v + half_track * w) / r  # φ̇_R
    speed_l = (v - half_track * w) / r  # φ̇_L
    if R[R_MOTOR] == DRIVE_SERVO:
        di_r = di_l = 0.0
        tau_r, tau_l = _servo_torques(cmd_r, cmd_l, v, w, P, R)
    elif R[R_MOTOR] != 0.0:
        gear, k_b, r_a, l_a = R[R_GEAR], R[R_BACK_EMF], R[R_RESISTANCE], R[R_INDUCTANCE]
        # eqs. 3.92–3.95: L_a di/dt = u − R_a i − k_b N_g φ̇; τ = N_g k_m i
        di_r = (cmd_r - r_a * i_r - k_b * gear * speed_r) / l_a
        di_l = (cmd_l - r_a * i_l - k_b * gear * speed_l) / l_a
        tau_r = gear * R[R_TORQUE_CONSTANT] * i_r
        tau_l = gear * R[R_TORQUE_CONSTANT] * i_l
    else:
        di_r = di_l = 0.0
        tau_r, tau_l = cmd_r, cmd_l
    # Section 5.2.3: τ_d = A sin(f t) on both wheels (interpretation 3.4: on N_g k_m i)
    dist = P[P_DIST_AMP] * math.sin(P[P_DIST_FREQ] * t)
    tr, tl = tau_r + dist, tau_l + dist
    # eq. 3.34: kinematics with the centre of mass offset d
    c, sn = math.cos(th), math.sin(th)
    dx = v * c - d * w * sn
    dy = v * sn + d * w * c
    # Appendix A1 or eq. 3.88, with the wheels' inertia and gear friction (the kernel's `_accelerations`)
    dv, dw = _accelerations(v, w, tr, tl, P)
    return (dx, dy, w, dv, dw, di_r, di_l, speed_r, speed_l), tau_r, tau_l


@njit(inline="always")
def _continuous_stage(x, y, th, v, w, z1, z2, f1, f2, i_r, i_l, ref, j, t, G, P, R):
    """Rates with the controller (and the drive, on the true wheel speeds) at the state, and what is recorded."""
    tau_r, tau_l, vc, wc, ex, ey, eth, e1, e2, dz1, dz2, df1, df2 = _control(x, y, th, v, w, z1, z2, f1, f2,
                                                                           ref, j, t, G, P)
    r, half_track = P[P_PLANT + 2], P[P_PLANT + 3]
    cur = volt = 0.0
    u_r, u_l = tau_r, tau_l
    servo = R[R_MOTOR] == DRIVE_SERVO
    if servo:
        u_r, u_l = _setpoints(vc, wc, P, R)
    elif R[R_MOTOR] != 0.0:
        u_r, cur_r, volt_r = _drive(tau_r, (v + half_track * w) / r, R)
        u_l, cur_l, volt_l = _drive(tau_l, (v - half_track * w) / r, R)
        cur, volt = max(cur_r, cur_l), max(volt_r, volt_l)
    rates, wheel_r, wheel_l = _plant(x, y, th, v, w, i_r, i_l, u_r, u_l, t, P, R)
    limit = R[R_SERVO_TORQUE] if servo else P[P_TORQUE_LIMIT]
    if servo:  # the command being applied is the servo's own torque
        tau_r, tau_l = wheel_r, wheel_l
    torque_limited = 1.0 if abs(tau_r) >= limit or abs(tau_l) >= limit else 0.0
    ds = (rates[0], rates[1], rates[2], rates[3], rates[4], dz1, dz2, df1, df2, rates[5], rates[6], rates[7],
          rates[8])
    return ds, (wheel_r, wheel_l, vc, wc, ex, ey, eth, u_r, u_l, tau_r, tau_l), (torque_limited, cur, volt)


@njit(inline="always")
def _held_stage(x, y, th, v, w, i_r, i_l, cmd_r, cmd_l, t, P, R):
    """Rates under the held command (the controller's continuous states stay still) and the wheel torques."""
    rates, wheel_r, wheel_l = _plant(x, y, th, v, w, i_r, i_l, cmd_r, cmd_l, t, P, R)
    ds = (rates[0], rates[1], rates[2], rates[3], rates[4], 0.0, 0.0, 0.0, 0.0, rates[5], rates[6], rates[7],
          rates[8])
    return ds, wheel_r, wheel_l


@njit(inline="always")
def _rates(x, y, th, v, w, z1, z2, f1, f2, i_r, i_l, sampled, cmd_r, cmd_l, ref, j, t, G, P, R):
    """The state's rates at an RK4 stage: under the held command, or with the continuous controller."""
    if sampled:
        return _held_stage(x, y, th, v, w, i_r, i_l, cmd_r, cmd_l, t, P, R)[0]
    return _continuous_stage(x, y, th, v, w, z1, z2, f1, f2, i_r, i_l, ref, j, t, G, P, R)[0]


@njit(inline="always")
def _pose_error(x, y, th, ref, j):
    """e_x, e_y, e_θ of eq. 4.24 at the true state against reference row j."""
    xr, yr, thr = ref[j, 0], ref[j, 1], ref[j, 2]
    c, sn = math.cos(th), math.sin(th)
    return c * (xr - x) + sn * (yr - y), -sn * (xr - x) + c * (yr - y), wrap_angle(thr - th)


@njit(cache=True)
def run_realistic(s0, ref, G, P, R, noise, series, record, epose, metrics):
    """Integrate one simulation with the realism layers of R; fill `metrics` (N_REALISTIC_METRICS) and `series`
    rows (N_REALISTIC_CHANNELS) when `record`. Same conventions as `kernel.run`: reference at half-steps, metrics over every
    dt sample from the true state, stop at the first non-finite state or beyond the divergence bound."""
    dt, n = P[P_DT], int(P[P_STEPS])
    per_sample, delay = int(R[R_STEPS_PER_SAMPLE]), int(R[R_DELAY])
    sampled = per_sample > 0
    period = per_sample * dt
    x, y, th, v, w, z1, z2, f1, f2 = s0[0], s0[1], s0[2], s0[3], s0[4], s0[5], s0[6], s0[7], s0[8]
    i_r, i_l, p_r, p_l = s0[S_CURRENT], s0[S_CURRENT + 1], s0[S_ANGLE], s0[S_ANGLE + 1]
    queue = np.zeros((delay + 1, Q_SIZE))
    # the controller's discrete states c0..c3 at the next sample; the previous encoder readings
    zd1 = zd2 = fd1 = fd2 = 0.0
    read_r = read_l = 0.0
    vc = wc = v_m = w_m = 0.0
    cmd_r = cmd_l = tau_cr = tau_cl = 0.0
    torque_lim = current_lim = voltage_lim = 0.0  # 1.0 while that limit clips the command being applied
    limit = P[P_TORQUE_LIMIT]
    motor = R[R_MOTOR] == DRIVE_MOTOR
    servo = R[R_MOTOR] == DRIVE_SERVO

    acc = TRACKING_START
    electric = g_electric = peak_i = peak_u = 0.0
    n_torque = n_current = n_voltage = 0.0
    diverged, diverged_at, count = 0.0, -1.0, 0
    bound = divergence_bound(s0, ref, P)
    for k in range(n + 1):
        t = k * dt
        if sampled and k % per_sample == 0:
            sample = k // per_sample
            x_m, y_m, th_m = x, y, th
            if R[R_NOISE] != 0.0:
                x_m += noise[sample, 0]
                y_m += noise[sample, 1]
                th_m += noise[sample, 2]
            v_m, w_m, speed_r, speed_l, read_r, read_l = _measured_velocity(v, w, p_r, p_l, read_r, read_l,
                                                                            sample, period, P, R)
            # interpretation 1.3: the controller's discrete form at the measurement, its states c_k → c_{k+1}
            j = 2 * k
            u1, u2, vc, wc, zd1, zd2, fd1, fd2 = sampled_law(
                t, x_m, y_m, th_m, v_m, w_m, zd1, zd2, fd1, fd2, ref[j, 0], ref[j, 1], ref[j, 2], ref[j, 3],
                ref[j, 4], ref[j, 5], ref[j, 6], G, P, period)
            tau_r, tau_l = _computed_torque(u1, u2, v_m, w_m, P)
            slot = sample % (delay + 1)
            queue[slot, 0], queue[slot, 1] = tau_r, tau_l
            queue[slot, Q_TAU], queue[slot, Q_TAU + 1] = tau_r, tau_l
            queue[slot, Q_TORQUE] = 1.0 if abs(tau_r) >= limit or abs(tau_l) >= limit else 0.0
            queue[slot, Q_CURRENT] = queue[slot, Q_VOLTAGE] = 0.0
            if servo:  # wheel-speed setpoints; the torque limit is the servo's, seen at every step below
                queue[slot, 0], queue[slot, 1] = _setpoints(vc, wc, P, R)
                queue[slot, Q_TORQUE] = 0.0
            if motor:
                u_r, cur_r, volt_r = _drive(tau_r, speed_r, R)
                u_l, cur_l, volt_l = _drive(tau_l, speed_l, R)
                queue[slot, 0], queue[slot, 1] = u_r, u_l
                queue[slot, Q_CURRENT] = max(cur_r, cur_l)
                queue[slot, Q_VOLTAGE] = max(volt_r, volt_l)
            if sample >= delay:
                applied = (sample - delay) % (delay + 1)
                cmd_r, cmd_l = queue[applied, 0], queue[applied, 1]
                torque_lim = queue[applied, Q_TORQUE]
                current_lim = queue[applied, Q_CURRENT]
                voltage_lim = queue[applied, Q_VOLTAGE]
                tau_cr, tau_cl = queue[applied, Q_TAU], queue[applied, Q_TAU + 1]
        if sampled:
            k1, wheel_r, wheel_l = _held_stage(x, y, th, v, w, i_r, i_l, cmd_r, cmd_l, t, P, R)
            ex, ey, eth = _pose_error(x, y, th, ref, 2 * k)
            u_r, u_l = (cmd_r, cmd_l) if motor else (0.0, 0.0)
            if servo:  # what the servo applies, against its own limit
                tau_cr, tau_cl = wheel_r, wheel_l
                torque_lim = 1.0 if max(abs(wheel_r), abs(wheel_l)) >= R[R_SERVO_TORQUE] else 0.0
        else:
            k1, signals, flags = _continuous_stage(x, y, th, v, w, z1, z2, f1, f2, i_r, i_l, ref, 2 * k, t, G, P, R)
            wheel_r, wheel_l, vc, wc, ex, ey, eth, u_r, u_l, tau_cr, tau_cl = signals
            torque_lim, current_lim, voltage_lim = flags
            v_m, w_m = v, w
        ev, ew = vc - v, wc - w
        ep = math.sqrt(ex * ex + ey * ey)
        finite = (math.isfinite(x) and math.isfinite(y) and math.isfinite(th) and math.isfinite(v)
                  and math.isfinite(w) and math.isfinite(z1) and math.isfinite(z2) and math.isfinite(f1)
                  and math.isfinite(f2) and math.isfinite(i_r) and math.isfinite(i_l) and math.isfinite(p_r)
                  and math.isfinite(p_l))
        if not finite or not math.isfinite(wheel_r + wheel_l + ev + ew) or not ep <= bound:
            diverged, diverged_at = 1.0, t
            break
        if not motor:
            u_r = u_l = 0.0
        if record:
            row = series[k]
            row[0], row[1], row[2], row[3] = t, x, y, th
            row[4], row[5], row[6] = ref[2 * k, 0], ref[2 * k, 1], ref[2 * k, 2]
            row[7], row[8], row[9], row[10] = v, w, vc, wc
            row[11], row[12], row[13], row[14], row[15] = ex, ey, eth, ev, ew
            row[16], row[17] = wheel_r, wheel_l
            row[18], row[19], row[20], row[21] = i_r, i_l, u_r, u_l
            row[22], row[23], row[24], row[25] = v_m, w_m, tau_cr, tau_cl
        acc = track_sample(acc, k, t, dt, ex, ey, eth, ev, ew, wheel_r, wheel_l, ep)
        power = u_r * i_r + u_l * i_l
        electric, g_electric = trapezoid(electric, g_electric, power, k, dt), power  # ∫ Σ u_j i_j dt
        peak_i = max(peak_i, abs(i_r), abs(i_l))
        peak_u = max(peak_u, abs(u_r), abs(u_l))
        n_torque += torque_lim
        n_current += current_lim
        n_voltage += voltage_lim
        epose[k] = ep
        count += 1
        if k == n:
            break
        # Classical RK4 at dt; with sampled control the command is constant over the step
        h = 0.5 * dt
        k2 = _rates(x + h * k1[0], y + h * k1[1], th + h * k1[2], v + h * k1[3], w + h * k1[4], z1 + h * k1[5],
                    z2 + h * k1[6], f1 + h * k1[7], f2 + h * k1[8], i_r + h * k1[9], i_l + h * k1[10],
                    sampled, cmd_r, cmd_l, ref, 2 * k + 1, t + h, G, P, R)
        k3 = _rates(x + h * k2[0], y + h * k2[1], th + h * k2[2], v + h * k2[3], w + h * k2[4], z1 + h * k2[5],
                    z2 + h * k2[6], f1 + h * k2[7], f2 + h * k2[8], i_r + h * k2[9], i_l + h * k2[10],
                    sampled, cmd_r, cmd_l, ref, 2 * k + 1, t + h, G, P, R)
        k4 = _rates(x + dt * k3[0], y + dt * k3[1], th + dt * k3[2], v + dt * k3[3], w + dt * k3[4],
                    z1 + dt * k3[5], z2 + dt * k3[6], f1 + dt * k3[7], f2 + dt * k3[8], i_r + dt * k3[9],
                    i_l + dt * k3[10], sampled, cmd_r, cmd_l, ref, 2 * k + 2, t + dt, G, P, R)
        q = dt / 6.0
        x += q * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0])
        y += q * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1])
        th += q * (k1[2] + 2.0 * k2[2] + 2.0 * k3[2] + k4[2])
        v += q * (k1[3] + 2.0 * k2[3] + 2.0 * k3[3] + k4[3])
        w += q * (k1[4] + 2.0 * k2[4] + 2.0 * k3[4] + k4[4])
        z1 += q * (k1[5] + 2.0 * k2[5] + 2.0 * k3[5] + k4[5])
        z2 += q * (k1[6] + 2.0 * k2[6] + 2.0 * k3[6] + k4[6])
        f1 += q * (k1[7] + 2.0 * k2[7] + 2.0 * k3[7] + k4[7])
        f2 += q * (k1[8] + 2.0 * k2[8] + 2.0 * k3[8] + k4[8])
        i_r += q * (k1[9] + 2.0 * k2[9] + 2.0 * k3[9] + k4[9])
        i_l += q * (k1[10] + 2.0 * k2[10] + 2.0 * k3[10] + k4[10])
        p_r += q * (k1[11] + 2.0 * k2[11] + 2.0 * k3[11] + k4[11])
        p_l += q * (k1[12] + 2.0 * k2[12] + 2.0 * k3[12] + k4[12])
    finish_tracking(metrics, count, dt, acc, diverged, diverged_at, epose, P)
    c = max(count, 1)
    e0 = R_FIRST_EXTRA_METRIC
    metrics[e0], metrics[e0 + 1], metrics[e0 + 2] = peak_i, peak_u, electric
    metrics[e0 + 3], metrics[e0 + 4], metrics[e0 + 5] = n_torque / c, n_current / c, n_voltage / c
    return count


@njit(cache=True, parallel=True)
def run_realistic_batch(s0, ref, G_rows, P, R, noise, out):
    """`run_realistic` for every gain row, in parallel over the population, keeping no series."""
    n = int(P[P_STEPS])
    empty = np.empty((0, N_REALISTIC_CHANNELS))
    record = empty.shape[0] > 0  # False as a run-time bool: a literal False would compile `run` anew
    for i in prange(G_rows.shape[0]):
        epose = np.empty(n + 1)
        run_realistic(s0, ref, G_rows[i], P, R, noise, empty, record, epose, out[i])


@njit(cache=True, parallel=True)
def run_realistic_ensemble(S0, ref, G, P, R, noise, out):
    """`run_realistic` for every row of (S0, G, P, R, noise), in parallel over the setups, keeping no series."""
    n = int(P[0, P_STEPS])
    empty = np.empty((0, N_REALISTIC_CHANNELS))
    record = empty.shape[0] > 0  # False as a run-time bool: a literal False would compile `run` anew
    for i in prange(S0.shape[0]):
        epose = np.empty(n + 1)
        run_realistic(S0[i], ref, G[i], P[i], R[i], noise[i], empty, record, epose, out[i])
