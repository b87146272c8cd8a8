"""A test oracle: the RK4 loop as it was before controllers became a registry, kept verbatim.

One loop for the three built-in controllers, choosing the control law at run time from P[P_CONTROLLER]
(0, 1, 2: their registry indices) — the monolithic kernel that `wmrlab.core.specialise`'s per-controller loops
replaced. `scripts/bench_oracles.py` times both side by side, and the tests check that the specialised loops
give the same numbers bit for bit. Same parameter, state, channel and metric layouts as `wmrlab.core.kernel`.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from wmrlab.core.kernel import (N_CHANNELS, TAIL_FRACTION, P_BOUND, P_CONTROLLER, P_DIST_AMP, P_DIST_FREQ, P_DT, P_DYNAMICS,
                                P_FILTER_N, P_NOMINAL, P_NPID_DELTA, P_PLANT, P_SETTLE_FLOOR, P_SETTLE_FRACTION,
                                P_STEPS, P_TORQUE_LIMIT, wrap_angle)


@njit(cache=True, inline="always")
def _control(x, y, th, v, w, z1, z2, f1, f2, ref, j, G, P):
    """Controller at the state (x … f2) against reference row j: torques and the signals worth recording."""
    xr, yr, thr, vr, wr, vrd, wrd = ref[j, 0], ref[j, 1], ref[j, 2], ref[j, 3], ref[j, 4], ref[j, 5], ref[j, 6]
    kx, ky, kth = G[0], G[1], G[2]
    c, sn = math.cos(th), math.sin(th)
    # eq. 4.24: pose error in the robot frame
    ex = c * (xr - x) + sn * (yr - y)
    ey = -sn * (xr - x) + c * (yr - y)
    eth = wrap_angle(thr - th)
    se, ce = math.sin(eth), math.cos(eth)
    # eq. 4.36: kinematic backstepping law
    vc = vr * ce + kx * ex
    wc = wr + ky * vr * ey + kth * vr * se
    e1 = vc - v
    e2 = wc - w
    controller = P[P_CONTROLLER]
    m, inertia, r, half_track, d = P[P_NOMINAL], P[P_NOMINAL + 1], P[P_NOMINAL + 2], P[P_NOMINAL + 3], P[P_NOMINAL + 4]
    dz1 = dz2 = df1 = df2 = 0.0
    if controller == 0.0:
        # eq. 4.32 with the actual v, ω and d
        dex = w * ey - v + vr * ce
        dey = -w * (d + ex) + vr * se
        deth = wr - w
        # eq. 4.49
        vcd = vrd * ce - vr * deth * se + kx * dex
        wcd = wrd + ky * vrd * ey + ky * vr * dey + kth * vrd * se + kth * vr * deth * ce
        # eq. 4.46: u = ẇ_c + K_b (w_c − w)
        u1 = vcd + G[3] * e1
        u2 = wcd + G[4] * e2
    else:
        n_filter = P[P_FILTER_N]
        # Filtered derivative as in Simulink's PID block: D = N (e − f), ḟ = D
        d1 = n_filter * (e1 - f1)
        d2 = n_filter * (e2 - f2)
        if controller == 2.0:
            # eqs. 4.67–4.68: the integrator sees exp(−e²/(2Δ²)) e
            two_delta_sq = 2.0 * P[P_NPID_DELTA] * P[P_NPID_DELTA]
            dz1 = math.exp(-e1 * e1 / two_delta_sq) * e1
            dz2 = math.exp(-e2 * e2 / two_delta_sq) * e2
        else:
            dz1, dz2 = e1, e2
        df1, df2 = d1, d2
        # eq. 4.64 per loop
        u1 = G[3] * e1 + G[4] * z1 + G[5] * d1
        u2 = G[6] * e2 + G[7] * z2 + G[8] * d2
    # eq. 4.42: τ = Ē⁻¹ (H̄ u + C̄ w) with the nominal model
    if P[P_DYNAMICS] == 0.0:
        f1 = m * u1
        f2 = (inertia - m * d * d) * u2
    else:
        f1 = m * u1 - m * d * w * w
        f2 = inertia * u2 + m * d * w * v
    tau_r = 0.5 * r * (f1 + f2 / half_track)
    tau_l = 0.5 * r * (f1 - f2 / half_track)
    limit = P[P_TORQUE_LIMIT]
    tau_r = min(max(tau_r, -limit), limit)
    tau_l = min(max(tau_l, -limit), limit)
    return tau_r, tau_l, vc, wc, ex, ey, eth, e1, e2, dz1, dz2, df1, df2


@njit(cache=True, inline="always")
def _derivative(x, y, th, v, w, z1, z2, f1, f2, ref, j, t, G, P):
    """(ṡ as a 9-tuple, the controller's outputs at s); the state travels as scalars, never through memory."""
    tau_r, tau_l, vc, wc, ex, ey, eth, e1, e2, dz1, dz2, df1, df2 = _control(x, y, th, v, w, z1, z2, f1, f2,
                                                                           ref, j, G, P)
    m, inertia, r, half_track, d = P[P_PLANT], P[P_PLANT + 1], P[P_PLANT + 2], P[P_PLANT + 3], P[P_PLANT + 4]
    # Section 5.2.3: τ_d = A sin(f t) on both wheels, plant only
    dist = P[P_DIST_AMP] * math.sin(P[P_DIST_FREQ] * t)
    tr, tl = tau_r + dist, tau_l + dist
    # eq. 3.34: kinematics with the centre of mass offset d
    dx = v * math.cos(th) - d * w * math.sin(th)
    dy = v * math.sin(th) + d * w * math.cos(th)
    if P[P_DYNAMICS] == 0.0:
        # Appendix A1: v̇ = (τ_r + τ_l)/(r m), ω̇ = L (τ_r − τ_l)/(r (I − m d²))
        dv = (tr + tl) / (r * m)
        dw = half_track * (tr - tl) / (r * (inertia - m * d * d))
    else:
        # eq. 3.88
        dv = ((tr + tl) / r + m * d * w * w) / m
        dw = (half_track * (tr - tl) / r - m * d * w * v) / inertia
    return (dx, dy, w, dv, dw, dz1, dz2, df1, df2), (tau_r, tau_l, vc, wc, ex, ey, eth, e1, e2)


@njit(cache=True)
def run(s0, ref, G, P, series, record, epose, metrics):
    """Integrate one simulation with classical RK4; fill `metrics` (and `series` rows when `record`).

    `ref` holds the reference at the half-steps t = j·dt/2, j = 0..2n. `epose` (n+1) receives e_pose per
    sample for the settling time. Stops at the first sample whose state is non-finite or whose position
    error exceeds the divergence bound (P_BOUND beyond the initial position error, so that a far start is not
    taken for a blow-up).
    """
    dt, n = P[P_DT], int(P[P_STEPS])
    x, y, th, v, w, z1, z2, f1, f2 = s0[0], s0[1], s0[2], s0[3], s0[4], s0[5], s0[6], s0[7], s0[8]
    sum_ex2 = sum_ey2 = sum_eth2 = 0.0
    itae = iae = ise = energy = 0.0
    g_itae = g_iae = g_ise = g_energy = 0.0
    peak, peak_t, peak_tau = 0.0, 0.0, 0.0
    diverged, diverged_at, count = 0.0, -1.0, 0
    bound = P[P_BOUND] + math.hypot(ref[0, 0] - s0[0], ref[0, 1] - s0[1])
    for k in range(n + 1):
        t = k * dt
        k1, signals = _derivative(x, y, th, v, w, z1, z2, f1, f2, ref, 2 * k, t, G, P)
        tau_r, tau_l, vc, wc, ex, ey, eth, ev, ew = signals
        ep = math.sqrt(ex * ex + ey * ey)
        finite = (math.isfinite(x) and math.isfinite(y) and math.isfinite(th) and math.isfinite(v)
                  and math.isfinite(w) and math.isfinite(z1) and math.isfinite(z2) and math.isfinite(f1)
                  and math.isfinite(f2))
        if not finite or not math.isfinite(tau_r + tau_l + ev + ew) or not ep <= bound:
            diverged, diverged_at = 1.0, t
            break
        if record:
            row = series[k]
            row[0], row[1], row[2], row[3] = t, x, y, th
            row[4], row[5], row[6] = ref[2 * k, 0], ref[2 * k, 1], ref[2 * k, 2]
            row[7], row[8], row[9], row[10] = v, w, vc, wc
            row[11], row[12], row[13], row[14], row[15] = ex, ey, eth, ev, ew
            row[16], row[17] = tau_r, tau_l
        # Metrics over the samples (interpretation 11); trapezoidal integrals as in Appendix B1
        sum_ex2 += ex * ex
        sum_ey2 += ey * ey
        sum_eth2 += eth * eth
        abs_sum = abs(ex) + abs(ey) + abs(eth) + abs(ev) + abs(ew)
        sq_sum = ex * ex + ey * ey + eth * eth + ev * ev + ew * ew
        tau_sq = tau_r * tau_r + tau_l * tau_l
        if k > 0:
            itae += 0.5 * dt * (g_itae + t * abs_sum)
            iae += 0.5 * dt * (g_iae + abs_sum)
            ise += 0.5 * dt * (g_ise + sq_sum)
            energy += 0.5 * dt * (g_energy + tau_sq)
        g_itae, g_iae, g_ise, g_energy = t * abs_sum, abs_sum, sq_sum, tau_sq
        if ep > peak:
            peak, peak_t = ep, t
        peak_tau = max(peak_tau, abs(tau_r), abs(tau_l))
        epose[k] = ep
        count += 1
        if k == n:
            break
        # Classical RK4, controller evaluated at every stage
        h = 0.5 * dt
        k2 = _derivative(x + h * k1[0], y + h * k1[1], th + h * k1[2], v + h * k1[3], w + h * k1[4],
                         z1 + h * k1[5], z2 + h * k1[6], f1 + h * k1[7], f2 + h * k1[8],
                         ref, 2 * k + 1, t + h, G, P)[0]
        k3 = _derivative(x + h * k2[0], y + h * k2[1], th + h * k2[2], v + h * k2[3], w + h * k2[4],
                         z1 + h * k2[5], z2 + h * k2[6], f1 + h * k2[7], f2 + h * k2[8],
                         ref, 2 * k + 1, t + h, G, P)[0]
        k4 = _derivative(x + dt * k3[0], y + dt * k3[1], th + dt * k3[2], v + dt * k3[3], w + dt * k3[4],
                         z1 + dt * k3[5], z2 + dt * k3[6], f1 + dt * k3[7], f2 + dt * k3[8],
                         ref, 2 * k + 2, t + dt, G, P)[0]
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
    _finish_metrics(metrics, count, dt, sum_ex2, sum_ey2, sum_eth2, itae, iae, ise, peak, peak_t,
                    peak_tau, energy, diverged, diverged_at, epose, P)
    return count


@njit(cache=True)
def _finish_metrics(M, count, dt, sum_ex2, sum_ey2, sum_eth2, itae, iae, ise, peak, peak_t, peak_tau,
                    energy, diverged, diverged_at, epose, P):
    c = max(count, 1)
    M[0] = math.sqrt(sum_ex2 / c)
    M[1] = math.sqrt(sum_ey2 / c)
    M[2] = math.sqrt(sum_eth2 / c)
    M[3] = math.sqrt((sum_ex2 + sum_ey2) / c)
    M[4], M[5], M[6] = itae, iae, ise
    M[7], M[8] = peak, peak_t
    # Settling: first sample time after which e_pose stays within max(fraction·peak, floor)
    band = max(P[P_SETTLE_FRACTION] * peak, P[P_SETTLE_FLOOR])
    last_out = -1
    for i in range(count - 1, -1, -1):
        if epose[i] > band:
            last_out = i
            break
    M[9] = 0.0 if last_out < 0 else min(last_out + 1, count - 1) * dt
    M[10], M[11] = peak_tau, energy
    first_tail = int(math.ceil((1.0 - TAIL_FRACTION) * (count - 1) - 1e-9)) if count > 0 else 0
    tail = 0.0  # final_epose, as the core kernel
    for i in range(max(first_tail, 0), count):
        tail = max(tail, epose[i])
    M[12] = tail
    M[13], M[14], M[15] = diverged, diverged_at, count


@njit(cache=True, parallel=True)
def run_batch(s0, ref, G_rows, P, out):
    """`run` for every gain row, in parallel over the population, keeping no series."""
    n = int(P[P_STEPS])
    empty = np.empty((0, N_CHANNELS))
    for i in prange(G_rows.shape[0]):
        epose = np.empty(n + 1)
        run(s0, ref, G_rows[i], P, empty, False, epose, out[i])


def simulate_monolithic(setup) -> tuple[np.ndarray, np.ndarray]:
    """The series and metric vector of `simulate(setup)` as it was before the registry: the same steps around
    this kernel."""
    from wmrlab.core.simulate import kernel_initial_state, kernel_parameters, reference_table
    from wmrlab.core.gains import gains_vector
    from wmrlab.core.kernel import N_METRICS

    ref = reference_table(setup.trajectory, setup.dt, setup.steps)
    series = np.empty((setup.steps + 1, N_CHANNELS))
    metrics = np.empty(N_METRICS)
    count = run(kernel_initial_state(setup), ref, gains_vector(setup.gains), kernel_parameters(setup), series,
                True, np.empty(setup.steps + 1), metrics)
    return series[:count], metrics
