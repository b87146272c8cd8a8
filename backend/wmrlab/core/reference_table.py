"""The reference table in compiled code and in chunks: memory bounded, cost linear in the duration.

The trajectory's derivatives are taken a chunk of samples at a time: in compiled code, into one reused chunk
buffer, for a trajectory with `compiled_derivatives` (the closed forms); through numpy for a formula, whose
derivative tree then holds one chunk-sized array per node, never one of the run's length. The profile of eqs. 4.1–4.4 — heading,
speed, turn rate and their rates — is computed by a numba loop that carries the heading's unwrapping and the
held heading of a standing reference across chunks. From the same derivatives its numbers are
`trajectories.reference_profile`'s, bit for bit: the same operations in the same order (numpy's `unwrap`, `mod`
and `cumsum` written out); the heading alone is numpy's arctan2 of each chunk, since libm's atan2 differs from it
in the last bit. A formula's derivatives are numpy's own; a closed form's, on the grid, take their sines and
cosines from `phase_grid.sin_cos_on_grid`, within a few units in the last place of numpy's.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from wmrlab.core.formula import distinct_nodes
from wmrlab.core.trajectories import Formula, Trajectory
from wmrlab.core.trajectories.profile import _MIN_SPEED_SQ

# Samples per chunk for the closed-form trajectories (their derivative buffer, 8 floats a sample, stays in
# cache); a formula's chunk shrinks with its derivative tree so that its node arrays together stay near
# _FORMULA_FLOATS floats (32 MB).
_CHUNK = 4096
_FORMULA_FLOATS = 1 << 22
_MIN_CHUNK = 256

# Carried between chunks: [raw heading of the previous sample, accumulated unwrap correction, heading held
# while standing (the last moving one, or the first sample's before any), index of the first moving sample
# (−1: none yet)].


@njit(cache=True)
def _numpy_mod(a, b):
    """np.mod for floats: fmod with the sign of the divisor."""
    m = np.fmod(a, b)
    if m != 0.0 and (b < 0.0) != (m < 0.0):
        m += b
    return m


@njit(cache=True)
def _profile_chunk(D, heading, start, count, out, base, carry):
    """Rows start … start+count−1 of the table, into out[start − base …], from the derivatives D[:, :, :count]
    (4, 2, ≥ count) and atan2(ẏ_r, ẋ_r) (eqs. 4.1–4.4); returns the first of those rows with a non-finite
    entry, or −1. A standing start takes its heading back to row `base` only: out holds no earlier rows.

    The heading comes from numpy's arctan2, whose last bit differs from libm's at some points.
    """
    period, half = 2.0 * math.pi, math.pi
    first_bad = -1
    previous, correction, held, first_moving = carry[0], carry[1], carry[2], carry[3]  # in registers
    for i in range(count):
        j = start + i
        x, y = D[0, 0, i], D[0, 1, i]
        dx, dy = D[1, 0, i], D[1, 1, i]
        ddx, ddy = D[2, 0, i], D[2, 1, i]
        dddx, dddy = D[3, 0, i], D[3, 1, i]
        speed_sq = dx * dx + dy * dy
        moving = speed_sq > _MIN_SPEED_SQ
        safe_sq = speed_sq if moving else 1.0
        # eq. 4.2: θ_r = atan2(ẏ_r, ẋ_r), unwrapped as np.unwrap does
        raw = heading[i]
        theta = raw
        if j > 0:
            dd = raw - previous
            correct = 0.0
            if not abs(dd) < half:  # a jump of π or more: brought into [−π, π) (π when it was positive)
                ddmod = _numpy_mod(dd + half, period) - half
                if ddmod == -half and dd > 0.0:
                    ddmod = half
                correct = ddmod - dd
            correction += correct
            theta = raw + correction
        previous = raw
        if j == 0:
            held = theta
        if moving:
            if first_moving < 0.0:  # the first moving sample: a standing start takes its heading
                first_moving = j
                for k in range(base, j):
                    out[k - base, 2] = theta
            held = theta
        else:
            theta = held  # standing still: the last defined heading holds (the first one before any)
        cross = ddy * dx - ddx * dy
        dot = dx * ddx + dy * ddy
        cross_dot = dddy * dx - dddx * dy  # d/dt (ÿẋ − ẍẏ)
        row = out[j - base]
        row[0], row[1], row[2] = x, y, theta
        row[3] = math.sqrt(speed_sq)  # eq. 4.1
        row[4] = cross / safe_sq if moving else 0.0  # eq. 4.3
        row[5] = dot / math.sqrt(safe_sq) if moving else 0.0
        row[6] = (cross_dot * speed_sq - 2.0 * cross * dot) / (safe_sq * safe_sq) if moving else 0.0
        # v·0 is ±0 for a finite v and NaN otherwise: the sum is nonzero exactly when an entry is not finite
        probe = ((row[0] * 0.0 + row[1] * 0.0) + (row[2] * 0.0 + row[3] * 0.0)
                 + (row[4] * 0.0 + row[5] * 0.0 + row[6] * 0.0))
        if probe != 0.0 and first_bad < 0:
            first_bad = j
    carry[0], carry[1], carry[2], carry[3] = previous, correction, held, first_moving
    return first_bad


def chunk_samples(trajectory: Trajectory) -> int:
    """How many samples one chunk of `trajectory`'s derivatives holds."""
    if isinstance(trajectory, Formula):
        nodes = sum(distinct_nodes(chain[-1], 1 << 30) for chain in trajectory._trees)
        return max(_MIN_CHUNK, min(_CHUNK, _FORMULA_FLOATS // max(nodes, 1)))
    return _CHUNK


def build_reference_table(trajectory: Trajectory, spacing: float, count: int) -> tuple[np.ndarray, int]:
    """The reference at t = j·spacing, j = 0..count−1: (table (count, 7) of x_r, y_r, θ_r, v_r, ω_r, v̇_r, ω̇_r,
    index of its first non-finite row or −1)."""
    out = np.empty((count, 7))
    stream = ReferenceStream(trajectory, spacing, count)
    stream.fill(out, count)
    return out, stream.first_bad


class ReferenceStream:
    """The rows of `build_reference_table`, handed out in order a block at a time into the caller's buffer: the
    same numbers bit for bit, in memory bounded by the block.

    A trajectory with `compiled_derivatives` fills one chunk buffer in compiled code; the others (a formula)
    give their derivatives chunk by chunk through numpy. `standing` tells that no row so far moves: a later
    first moving row would take its heading back to row 0, so a caller that has used earlier blocks needs the
    whole table instead.
    """

    def __init__(self, trajectory: Trajectory, spacing: float, count: int):
        self.spacing, self.count = spacing, count
        self.next_row, self.first_bad = 0, -1
        self._carry = np.array([0.0, 0.0, 0.0, -1.0])
        self._step = min(chunk_samples(trajectory), max(count, 1))
        compiled = getattr(trajectory, "compiled_derivatives", None)
        self._trajectory, self._compiled = trajectory, compiled
        if compiled is not None:
            self._fill, self._coefficients = compiled()
            self._D = np.empty((4, 2, self._step))
        self._heading = np.empty(self._step)

    @property
    def standing(self) -> bool:
        return self._carry[3] < 0.0

    def fill(self, out: np.ndarray, rows: int) -> None:
        """Rows next_row … next_row + rows − 1 into out[:rows]; raises ValueError beyond the table's end."""
        base, end = self.next_row, self.next_row + rows
        if end > self.count:
            raise ValueError(f"rows: {rows} from row {base} run past the table's {self.count}")
        step, heading, D = self._step, self._heading, getattr(self, "_D", None)
        for start in range(base, end, step):
            n = min(step, end - start)
            if self._compiled is not None:
                self._fill(self._coefficients, self.spacing, start, n, D)
            else:
                D = np.ascontiguousarray(self._trajectory.derivatives(np.arange(start, start + n) * self.spacing))
            np.arctan2(D[1, 1, :n], D[1, 0, :n], out=heading[:n])
            bad = _profile_chunk(D, heading, start, n, out, base, self._carry)
            if self.first_bad < 0 <= bad:
                self.first_bad = bad
        self.next_row = end
