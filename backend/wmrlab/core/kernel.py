"""The compiled RK4 loop: plant, controller and metrics, allocation-free inside the step.

Everything is scalar arithmetic: the state and the four RK4 stages live in local variables (tuples that the
compiler keeps in registers); memory is touched only to read the reference, gain and parameter vectors made by
`wmrlab.core.simulate` and to write the outputs. Their layouts are given by the constants below.

The loop's source (below LOOP_START) calls `law`, a controller's control law (`wmrlab.core.controllers`);
`wmrlab.core.specialise` compiles it once per controller with that law inlined. Call it through
`specialise.kernel_for(controller)`, or `simulate` / `simulate_batch`, never from this module.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

# Parameter vector P.
P_CONTROLLER, P_DYNAMICS, P_DT, P_STEPS = 0, 1, 2, 3  # P_CONTROLLER: the registry index, informative only
P_NOMINAL = 4  # m, I, r, L, d of the controller's model (indices 4..8)
P_PLANT = 9  # m, I, r, L, d of the simulated robot (indices 9..13)
P_TORQUE_LIMIT, P_DIST_AMP, P_DIST_FREQ, P_NPID_DELTA, P_FILTER_N, P_BOUND = 14, 15, 16, 17, 18, 19
P_SETTLE_FRACTION, P_SETTLE_FLOOR = 20, 21
# The wheels of the controller's model (22..26) and of the simulated robot (27..31): their inertia's share of
# H̄, 2 J_w/r² [kg] and 2 J_w L²/r² [kg·m²], then the gear friction's Coulomb c, viscous b and smoothing ω_ε
# (zeros leave the thesis's model unchanged)
P_NOMINAL_WHEEL, P_PLANT_WHEEL = 22, 27
W_MASS, W_SPIN, W_COULOMB, W_VISCOUS, W_SMOOTHING = 0, 1, 2, 3, 4
P_SIZE = 32

# State: pose, body velocities, the controller's own states c0..c3 (integrators, filters).
N_STATE = 9

# Series channels, one row per sample.
CHANNELS = ("t", "x", "y", "theta", "x_r", "y_r", "theta_r", "v", "omega", "v_c", "omega_c",
            "e_x", "e_y", "e_theta", "e_v", "e_omega", "tau_r", "tau_l")
N_CHANNELS = len(CHANNELS)

# Metric vector.
M_NAMES = ("rms_ex", "rms_ey", "rms_eth", "rms_epose", "itae", "iae", "ise", "peak_epose",
           "peak_epose_time", "settling_time", "peak_torque", "control_energy", "final_epose", "diverged",
           "diverged_at", "samples")
TAIL_FRACTION = 0.1  # final_epose: the largest e_pose over the last 10 % of the run
N_METRICS = len(M_NAMES)

_TWO_PI = 2.0 * math.pi


@njit(cache=True, inline="always")
def wrap_angle(a):
    """Wrap into [−π, π)."""
    return a - _TWO_PI * math.floor((a + math.pi) / _TWO_PI)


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
    # Tracking at the end: the largest e_pose over the samples of the last TAIL_FRACTION of the run
    first_tail = int(math.ceil((1.0 - TAIL_FRACTION) * (count - 1) - 1e-9)) if count > 0 else 0
    tail = 0.0
    for i in range(max(first_tail, 0), count):
        tail = max(tail, epose[i])
    M[12] = tail
    M[13], M[14], M[15] = diverged, diverged_at, count


# The metrics' running sums, carried through a loop as one tuple that the compiler keeps in registers:
# Σe_x², Σe_y², Σe_θ², ITAE, IAE, ISE, ∫(τ_r² + τ_l²), the previous sample's integrands of those four, the
# peak e_pose, its time and the peak |τ|. Shared by `run` and the realistic loop (`realistic_kernel`).
TRACKING_START = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)


# A run taken span by span (`run_span`) carries the running sums between spans in a vector C: TRACKING_START's
# 14 entries, then whether it diverged, when, and how many samples it has.
C_DIVERGED, C_DIVERGED_AT, C_COUNT = 14, 15, 16
N_CARRY = 17


@njit(cache=True, inline="always")
def trapezoid(total, previous, value, k, dt):
    """`total` plus the trapezoid between the previous sample's integrand and this one's (Appendix B1); the
    first sample (k = 0) adds nothing."""
    if k > 0:
        total += 0.5 * dt * (previous + value)
    return total


@njit(cache=True, inline="always")
def track_sample(acc, k, t, dt, ex, ey, eth, ev, ew, tau_r, tau_l, ep):
    """The running sums `acc` (layout TRACKING_START) after sample k at time t (interpretation 11)."""
    sum_ex2, sum_ey2, sum_eth2, itae, iae, ise, energy, g_itae, g_iae, g_ise, g_energy, peak, peak_t, peak_tau = acc
    sum_ex2 += ex * ex
    sum_ey2 += ey * ey
    sum_eth2 += eth * eth
    abs_sum = abs(ex) + abs(ey) + abs(eth) + abs(ev) + abs(ew)
    sq_sum = ex * ex + ey * ey + eth * eth + ev * ev + ew * ew
    tau_sq = tau_r * tau_r + tau_l * tau_l
    weighted = t * abs_sum  # eq. 4.70: the ITAE integrand
    itae = trapezoid(itae, g_itae, weighted, k, dt)
    iae = trapezoid(iae, g_iae, abs_sum, k, dt)
    ise = trapezoid(ise, g_ise, sq_sum, k, dt)
    energy = trapezoid(energy, g_energy, tau_sq, k, dt)
    if ep > peak:
        peak, peak_t = ep, t
    peak_tau = max(peak_tau, abs(tau_r), abs(tau_l))
    return (sum_ex2, sum_ey2, sum_eth2, itae, iae, ise, energy, weighted, abs_sum, sq_sum, tau_sq, peak, peak_t,
            peak_tau)


@njit(cache=True, inline="always")
def finish_tracking(M, count, dt, acc, diverged, diverged_at, epose, P):
    """Write the metric vector M from the running sums `acc` over `count` samples."""
    sum_ex2, sum_ey2, sum_eth2, itae, iae, ise, energy, _, _, _, _, peak, peak_t, peak_tau = acc
    _finish_metrics(M, count, dt, sum_ex2, sum_ey2, sum_eth2, itae, iae, ise, peak, peak_t, peak_tau, energy,
                    diverged, diverged_at, epose, P)


@njit(cache=True)
def divergence_bound(s0, ref, P):
    """The largest position error of a run that has not diverged: P_BOUND beyond the initial one."""
    return P[P_BOUND] + math.hypot(ref[0, 0] - s0[0], ref[0, 1] - s0[1])


@njit(cache=True)
def start_carry():
    """The carried vector C of a run before its first sample."""
    C = np.zeros(N_CARRY)
    C[C_DIVERGED_AT] = -1.0
    return C


@njit(cache=True)
def finish_carry(M, C, epose, P):
    """Write the metric vector M of a run taken span by span; returns its sample count."""
    acc = (C[0], C[1], C[2], C[3], C[4], C[5], C[6], C[7], C[8], C[9], C[10], C[11], C[12], C[13])
    count = int(C[C_COUNT])
    finish_tracking(M, count, P[P_DT], acc, C[C_DIVERGED], C[C_DIVERGED_AT], epose, P)
    return count


# ---------------------------------------------------------------------------------------------------------------
# The loop. Everything below LOOP_START is the source that `wmrlab.core.specialise` copies into one generated
# module per controller, with `law` bound to that controller's control law (inlined by numba), so that each
# controller gets its own compiled, cached RK4 loop. It is not called from this module.
LOOP_START = "# --- loop source ---"
# --- loop source ---


@njit(inline="always")
def _control(x, y, th, v, w, c0, c1, c2, c3, ref, j, t, G, P):
    """Controller at the state (x … c3) against reference row j: torques and the signals worth recording."""
    xr, yr, thr, vr, wr, vrd, wrd = ref[j, 0], ref[j, 1], ref[j, 2], ref[j, 3], ref[j, 4], ref[j, 5], ref[j, 6]
    u1, u2, vc, wc, dc0, dc1, dc2, dc3 = law(t, x, y, th, v, w, c0, c1, c2, c3, xr, yr, thr, vr, wr, vrd, wrd,
                                             G, P)
    c, sn = math.cos(th), math.sin(th)
    # eq. 4.24: pose error in the robot frame, for the metrics
    ex = c * (xr - x) + sn * (yr - y)
    ey = -sn * (xr - x) + c * (yr - y)
    eth = wrap_angle(thr - th)
    e1 = vc - v
    e2 = wc - w
    tau_r, tau_l = _computed_torque(u1, u2, v, w, P)
    return tau_r, tau_l, vc, wc, ex, ey, eth, e1, e2, dc0, dc1, dc2, dc3


@njit(inline="always")
def _gear_friction(wheel_speed, wheels, P):
    """τ_f = c tanh(φ̇/ω_ε) + b φ̇ of one wheel turning at φ̇, with the wheel parameters at P[wheels:]."""
    return (P[wheels + W_COULOMB] * math.tanh(wheel_speed / P[wheels + W_SMOOTHING])
            + P[wheels + W_VISCOUS] * wheel_speed)


@njit(inline="always")
def _has_friction(wheels, P):
    """Whether the gear friction at P[wheels:] is on (c, b >= 0: one comparison, no second branch)."""
    return P[wheels + W_COULOMB] + P[wheels + W_VISCOUS] != 0.0


@njit(inline="always")
def _inertias(base, wheels, P):
    """The diagonal of H̄ with the wheels' inertia: (m_t + 2 J_w/r², I − m_t d² + 2 J_w L²/r²) for `appendix`,
    (m_t + 2 J_w/r², I + 2 J_w L²/r²) for eq. 3.88."""
    m, inertia, d = P[base], P[base + 1], P[base + 4]
    if P[P_DYNAMICS] == 0.0:
        return m + P[wheels + W_MASS], inertia - m * d * d + P[wheels + W_SPIN]
    return m + P[wheels + W_MASS], inertia + P[wheels + W_SPIN]


@njit(inline="always")
def _computed_torque(u1, u2, v, w, P):
    """Wheel torques for the commanded accelerations u at (v, ω), saturated by the torque limit."""
    m, r, half_track, d = P[P_NOMINAL], P[P_NOMINAL + 2], P[P_NOMINAL + 3], P[P_NOMINAL + 4]
    h1, h2 = _inertias(P_NOMINAL, P_NOMINAL_WHEEL, P)
    # eq. 4.42: τ = Ē⁻¹ (H̄ u + C̄ w) with the nominal model
    if P[P_DYNAMICS] == 0.0:
        f1 = h1 * u1
        f2 = h2 * u2
    else:
        f1 = h1 * u1 - m * d * w * w
        f2 = h2 * u2 + m * d * w * v
    tau_r = 0.5 * r * (f1 + f2 / half_track)
    tau_l = 0.5 * r * (f1 - f2 / half_track)
    if _has_friction(P_NOMINAL_WHEEL, P):
        # the nominal model's gear friction, fed forward at the wheel speeds (v ± L ω)/r
        tau_r += _gear_friction((v + half_track * w) / r, P_NOMINAL_WHEEL, P)
        tau_l += _gear_friction((v - half_track * w) / r, P_NOMINAL_WHEEL, P)
    limit = P[P_TORQUE_LIMIT]
    return min(max(tau_r, -limit), limit), min(max(tau_l, -limit), limit)


@njit(inline="always")
def _accelerations(v, w, tr, tl, P):
    """(v̇, ω̇) of the simulated robot under the wheel torques τ_r, τ_l:
    (m_t + 2 J_w/r²) v̇ = (τ'_r + τ'_l)/r, (I − m_t d² + 2 J_w L²/r²) ω̇ = L (τ'_r − τ'_l)/r with
    τ'_j = τ_j − τ_f(φ̇_j) (Appendix A1), or eq. 3.88 with the same additions."""
    m, r, half_track, d = P[P_PLANT], P[P_PLANT + 2], P[P_PLANT + 3], P[P_PLANT + 4]
    if _has_friction(P_PLANT_WHEEL, P):
        tr -= _gear_friction((v + half_track * w) / r, P_PLANT_WHEEL, P)
        tl -= _gear_friction((v - half_track * w) / r, P_PLANT_WHEEL, P)
    h1, h2 = _inertias(P_PLANT, P_PLANT_WHEEL, P)
    if P[P_DYNAMICS] == 0.0:
        # Appendix A1: v̇ = (τ_r + τ_l)/(r m), ω̇ = L (τ_r − τ_l)/(r (I − m d²)), wheels added
        return (tr + tl) / (r * h1), half_track * (tr - tl) / (r * h2)
    # eq. 3.88, wheels added
    return ((tr + tl) / r + m * d * w * w) / h1, (half_track * (tr - tl) / r - m * d * w * v) / h2


@njit(inline="always")
def _derivative(x, y, th, v, w, c0, c1, c2, c3, ref, j, t, G, P):
    """(ṡ as a 9-tuple, the controller's outputs at s); the state travels as scalars, never through memory."""
    tau_r, tau_l, vc, wc, ex, ey, eth, e1, e2, dc0, dc1, dc2, dc3 = _control(x, y, th, v, w, c0, c1, c2, c3,
                                                                           ref, j, t, G, P)
    d = P[P_PLANT + 4]
    # Section 5.2.3: τ_d = A sin(f t) on both wheels, plant only
    dist = P[P_DIST_AMP] * math.sin(P[P_DIST_FREQ] * t)
    # eq. 3.34: kinematics with the centre of mass offset d
    dx = v * math.cos(th) - d * w * math.sin(th)
    dy = v * math.sin(th) + d * w * math.cos(th)
    dv, dw = _accelerations(v, w, tau_r + dist, tau_l + dist, P)
    return (dx, dy, w, dv, dw, dc0, dc1, dc2, dc3), (tau_r, tau_l, vc, wc, ex, ey, eth, e1, e2)


@njit(cache=True)
def run(s0, ref, G, P, series, record, epose, metrics):
    """Integrate one simulation with classical RK4; fill `metrics` (and `series` rows when `record`).

    `ref` holds the reference at the half-steps t = j·dt/2, j = 0..2n. `epose` (n+1) receives e_pose per
    sample for the settling time. Stops at the first sample whose state is non-finite or whose position
    error exceeds the divergence bound (P_BOUND beyond the initial position error, so that a far start is not
    taken for a blow-up).
    """
    S, C = s0.copy(), start_carry()
    run_span(S, C, 0, int(P[P_STEPS]) + 1, ref, G, P, series, record, epose, divergence_bound(s0, ref, P))
    return finish_carry(metrics, C, epose, P)


@njit(cache=True)
def run_span(S, C, first, end, ref, G, P, series, record, epose, bound):
    """Samples first … end−1 of one simulation (`run`), from the state S and the carried sums C, both updated
    in place; each sample but the last one (k = n) is followed by an RK4 step. `ref` row 2(k − first) + stage holds
    the reference at t = k·dt + stage·dt/2. Returns False once the run has ended (diverged, or k = n done).
    """
    dt, n = P[P_DT], int(P[P_STEPS])
    x, y, th, v, w, c0, c1, c2, c3 = S[0], S[1], S[2], S[3], S[4], S[5], S[6], S[7], S[8]
    acc = (C[0], C[1], C[2], C[3], C[4], C[5], C[6], C[7], C[8], C[9], C[10], C[11], C[12], C[13])
    diverged, diverged_at, count = C[C_DIVERGED], C[C_DIVERGED_AT], int(C[C_COUNT])
    going = True
    for k in range(first, end):
        t = k * dt
        j = 2 * (k - first)
        k1, signals = _derivative(x, y, th, v, w, c0, c1, c2, c3, ref, j, t, G, P)
        tau_r, tau_l, vc, wc, ex, ey, eth, ev, ew = signals
        ep = math.sqrt(ex * ex + ey * ey)
        finite = (math.isfinite(x) and math.isfinite(y) and math.isfinite(th) and math.isfinite(v)
                  and math.isfinite(w) and math.isfinite(c0) and math.isfinite(c1) and math.isfinite(c2)
                  and math.isfinite(c3))
        if not finite or not math.isfinite(tau_r + tau_l + ev + ew) or not ep <= bound:
            diverged, diverged_at, going = 1.0, t, False
            break
        if record:
            row = series[k]
            row[0], row[1], row[2], row[3] = t, x, y, th
            row[4], row[5], row[6] = ref[j, 0], ref[j, 1], ref[j, 2]
            row[7], row[8], row[9], row[10] = v, w, vc, wc
            row[11], row[12], row[13], row[14], row[15] = ex, ey, eth, ev, ew
            row[16], row[17] = tau_r, tau_l
        # Metrics over the samples (interpretation 11); trapezoidal integrals as in Appendix B1
        acc = track_sample(acc, k, t, dt, ex, ey, eth, ev, ew, tau_r, tau_l, ep)
        epose[k] = ep
        count += 1
        if k == n:
            going = False
            break
        # Classical RK4, controller evaluated at every stage
        h = 0.5 * dt
        k2 = _derivative(x + h * k1[0], y + h * k1[1], th + h * k1[2], v + h * k1[3], w + h * k1[4],
                         c0 + h * k1[5], c1 + h * k1[6], c2 + h * k1[7], c3 + h * k1[8],
                         ref, j + 1, t + h, G, P)[0]
        k3 = _derivative(x + h * k2[0], y + h * k2[1], th + h * k2[2], v + h * k2[3], w + h * k2[4],
                         c0 + h * k2[5], c1 + h * k2[6], c2 + h * k2[7], c3 + h * k2[8],
                         ref, j + 1, t + h, G, P)[0]
        k4 = _derivative(x + dt * k3[0], y + dt * k3[1], th + dt * k3[2], v + dt * k3[3], w + dt * k3[4],
                         c0 + dt * k3[5], c1 + dt * k3[6], c2 + dt * k3[7], c3 + dt * k3[8],
                         ref, j + 2, t + dt, G, P)[0]
        q = dt / 6.0
        x += q * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0])
        y += q * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1])
        th += q * (k1[2] + 2.0 * k2[2] + 2.0 * k3[2] + k4[2])
        v += q * (k1[3] + 2.0 * k2[3] + 2.0 * k3[3] + k4[3])
        w += q * (k1[4] + 2.0 * k2[4] + 2.0 * k3[4] + k4[4])
        c0 += q * (k1[5] + 2.0 * k2[5] + 2.0 * k3[5] + k4[5])
        c1 += q * (k1[6] + 2.0 * k2[6] + 2.0 * k3[6] + k4[6])
        c2 += q * (k1[7] + 2.0 * k2[7] + 2.0 * k3[7] + k4[7])
        c3 += q * (k1[8] + 2.0 * k2[8] + 2.0 * k3[8] + k4[8])
    S[0], S[1], S[2], S[3], S[4], S[5], S[6], S[7], S[8] = x, y, th, v, w, c0, c1, c2, c3
    for i in range(14):
        C[i] = acc[i]
    C[C_DIVERGED], C[C_DIVERGED_AT], C[C_COUNT] = diverged, diverged_at, count
    return going


@njit(cache=True, parallel=True)
def run_batch(s0, ref, G_rows, P, out):
    """`run` for every gain row, in parallel over the population, keeping no series."""
    n = int(P[P_STEPS])
    empty = np.empty((0, N_CHANNELS))
    record = empty.shape[0] > 0  # False as a run-time bool: a literal False would compile `run` anew
    for i in prange(G_rows.shape[0]):
        epose = np.empty(n + 1)
        run(s0, ref, G_rows[i], P, empty, record, epose, out[i])


@njit(cache=True, parallel=True)
def run_ensemble(S0, ref, G, P, out):
    """`run` for every row of (S0, G, P), in parallel over the setups, keeping no series."""
    n = int(P[0, P_STEPS])
    empty = np.empty((0, N_CHANNELS))
    record = empty.shape[0] > 0  # False as a run-time bool: a literal False would compile `run` anew
    for i in prange(S0.shape[0]):
        epose = np.empty(n + 1)
        run(S0[i], ref, G[i], P[i], empty, record, epose, out[i])
