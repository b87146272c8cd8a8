"""Sine and cosine of a phase that grows linearly over the reference's uniform time grid, in compiled code.

Sample j's phase is φ_j = (j·spacing)·rate. libm gives sin and cos at every ANCHOR-th sample and at the ANCHOR
offsets δ_m = (m·spacing)·rate; the samples between take the angle-addition formulas
sin(φ_a + δ_m) = sin φ_a cos δ_m + cos φ_a sin δ_m and cos(φ_a + δ_m) = cos φ_a cos δ_m − sin φ_a sin δ_m.
Each sample is computed from its anchor alone (no recurrence, so no error builds up along the run): its error is
that of libm on φ_j plus a few units in the last place, while a libm call on a phase of hundreds of radians costs
several times the two products. A sample's numbers depend only on its index, never on where a chunk starts.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

ANCHOR = 64


@njit(cache=True)
def sin_cos_on_grid(rate, spacing, start, count, s, c):
    """s[i], c[i] = sin φ_j, cos φ_j with φ_j = (j·spacing)·rate, j = start + i, for i < count."""
    offset_sin, offset_cos = np.empty(ANCHOR), np.empty(ANCHOR)
    for m in range(ANCHOR):
        delta = (float(m) * spacing) * rate
        offset_sin[m], offset_cos[m] = math.sin(delta), math.cos(delta)
    i = 0
    while i < count:
        j = start + i
        m0 = j % ANCHOR
        anchor = (float(j - m0) * spacing) * rate
        sa, ca = math.sin(anchor), math.cos(anchor)
        run = min(count - i, ANCHOR - m0)
        for k in range(run):
            sm, cm = offset_sin[m0 + k], offset_cos[m0 + k]
            s[i + k] = sa * cm + ca * sm
            c[i + k] = ca * cm - sa * sm
        i += run
