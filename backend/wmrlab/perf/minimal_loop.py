"""The benchmark's floor: BSC+NPID on Table 3.1's robot written as one allocation-free compiled RK4 loop.

Everything the kernel keeps general (controller choice, dynamics variant, nominal vs plant parameters,
saturation, disturbance, metrics, divergence checks) is fixed here: the robot's parameters and the NPID
options are literals, the state lives in local scalars, and the only memory touched is the shared reference
table and the series being written. It follows the same equations as `wmrlab.core.kernel`, so that its series
can be checked against the kernel's.
"""

from __future__ import annotations

import math

from numba import njit

# Table 3.1 and the NPID options of Appendix A5 / the interpretation, as literals.
_M, _I, _R, _L, _D = 120.0, 15.0656, 0.135, 0.33, 0.10
_N_FILTER, _TWO_DELTA_SQ = 100.0, 2.0


@njit(cache=True, inline="always")
def _rates(x, y, th, v, w, z1, z2, f1, f2, xr, yr, thr, vr, wr, kx, ky, kth, kp1, ki1, kd1, kp2, ki2, kd2):
    c, s = math.cos(th), math.sin(th)
    ex = c * (xr - x) + s * (yr - y)  # eq. 4.24
    ey = -s * (xr - x) + c * (yr - y)
    a = thr - th
    eth = a - 2.0 * math.pi * math.floor((a + math.pi) / (2.0 * math.pi))
    vc = vr * math.cos(eth) + kx * ex  # eq. 4.36
    wc = wr + ky * vr * ey + kth * vr * math.sin(eth)
    e1, e2 = vc - v, wc - w
    d1, d2 = _N_FILTER * (e1 - f1), _N_FILTER * (e2 - f2)
    u1 = kp1 * e1 + ki1 * z1 + kd1 * d1  # eq. 4.67
    u2 = kp2 * e2 + ki2 * z2 + kd2 * d2
    g1 = _M * u1  # eq. 4.42 (appendix model)
    g2 = (_I - _M * _D * _D) * u2
    tr = 0.5 * _R * (g1 + g2 / _L)
    tl = 0.5 * _R * (g1 - g2 / _L)
    return (v * c - _D * w * s, v * s + _D * w * c, w,  # eq. 3.34
            (tr + tl) / (_R * _M), _L * (tr - tl) / (_R * (_I - _M * _D * _D)),  # Appendix A1
            math.exp(-e1 * e1 / _TWO_DELTA_SQ) * e1, math.exp(-e2 * e2 / _TWO_DELTA_SQ) * e2,  # eq. 4.68
            d1, d2,
            vc, wc, ex, ey, eth, e1, e2, tr, tl)


@njit(cache=True)
def minimal_npid_loop(ref, dt, n, g, series):
    """Integrate from the origin at rest, writing the 18 channels of `kernel.CHANNELS` into `series`."""
    kx, ky, kth, kp1, ki1, kd1, kp2, ki2, kd2 = g[0], g[1], g[2], g[3], g[4], g[5], g[6], g[7], g[8]
    x = y = th = v = w = z1 = z2 = f1 = f2 = 0.0
    h = 0.5 * dt
    for k in range(n + 1):
        j = 2 * k
        r1 = _rates(x, y, th, v, w, z1, z2, f1, f2, ref[j, 0], ref[j, 1], ref[j, 2], ref[j, 3], ref[j, 4],
                    kx, ky, kth, kp1, ki1, kd1, kp2, ki2, kd2)
        row = series[k]
        row[0], row[1], row[2], row[3] = k * dt, x, y, th
        row[4], row[5], row[6], row[7], row[8] = ref[j, 0], ref[j, 1], ref[j, 2], v, w
        row[9], row[10], row[11], row[12], row[13] = r1[9], r1[10], r1[11], r1[12], r1[13]
        row[14], row[15], row[16], row[17] = r1[14], r1[15], r1[16], r1[17]
        if k == n:
            break
        m = j + 1
        r2 = _rates(x + h * r1[0], y + h * r1[1], th + h * r1[2], v + h * r1[3], w + h * r1[4],
                    z1 + h * r1[5], z2 + h * r1[6], f1 + h * r1[7], f2 + h * r1[8],
                    ref[m, 0], ref[m, 1], ref[m, 2], ref[m, 3], ref[m, 4],
                    kx, ky, kth, kp1, ki1, kd1, kp2, ki2, kd2)
        r3 = _rates(x + h * r2[0], y + h * r2[1], th + h * r2[2], v + h * r2[3], w + h * r2[4],
                    z1 + h * r2[5], z2 + h * r2[6], f1 + h * r2[7], f2 + h * r2[8],
                    ref[m, 0], ref[m, 1], ref[m, 2], ref[m, 3], ref[m, 4],
                    kx, ky, kth, kp1, ki1, kd1, kp2, ki2, kd2)
        e = j + 2
        r4 = _rates(x + dt * r3[0], y + dt * r3[1], th + dt * r3[2], v + dt * r3[3], w + dt * r3[4],
                    z1 + dt * r3[5], z2 + dt * r3[6], f1 + dt * r3[7], f2 + dt * r3[8], ref[e, 0], ref[e, 1],
                    ref[e, 2], ref[e, 3], ref[e, 4], kx, ky, kth, kp1, ki1, kd1, kp2, ki2, kd2)
        q = dt / 6.0
        x += q * (r1[0] + 2.0 * r2[0] + 2.0 * r3[0] + r4[0])
        y += q * (r1[1] + 2.0 * r2[1] + 2.0 * r3[1] + r4[1])
        th += q * (r1[2] + 2.0 * r2[2] + 2.0 * r3[2] + r4[2])
        v += q * (r1[3] + 2.0 * r2[3] + 2.0 * r3[3] + r4[3])
        w += q * (r1[4] + 2.0 * r2[4] + 2.0 * r3[4] + r4[4])
        z1 += q * (r1[5] + 2.0 * r2[5] + 2.0 * r3[5] + r4[5])
        z2 += q * (r1[6] + 2.0 * r2[6] + 2.0 * r3[6] + r4[6])
        f1 += q * (r1[7] + 2.0 * r2[7] + 2.0 * r3[7] + r4[7])
        f2 += q * (r1[8] + 2.0 * r2[8] + 2.0 * r3[8] + r4[8])
    return n + 1
