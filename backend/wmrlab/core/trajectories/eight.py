"""Eight shape x_r = −ax·sin(t/tx), y_r = ay·sin(t/ty) (eq. 5.2: ax = 5, tx = 5, ay = 10, ty = 10)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np
from numba import njit

from wmrlab.core.trajectories.base import Parameter, TrajectoryType
from wmrlab.core.trajectories.phase_grid import sin_cos_on_grid


@dataclass(frozen=True)
class Eight:
    """x_r = −ax·sin(t/tx), y_r = ay·sin(t/ty) (eq. 5.2: ax = 5, tx = 5, ay = 10, ty = 10)."""

    ax: float = 5.0
    ay: float = 10.0
    tx: float = 5.0
    ty: float = 10.0
    kind: ClassVar[str] = "eight"

    def derivatives(self, t):
        t = np.asarray(t, dtype=float)
        out = np.empty((4, 2, t.size))
        for axis, (amp, period, sign) in enumerate(((self.ax, self.tx, -1.0), (self.ay, self.ty, 1.0))):
            phase = t / period
            s, c = np.sin(phase), np.cos(phase)
            a = sign * amp
            out[0, axis] = a * s
            out[1, axis] = a * c / period
            out[2, axis] = -a * s / period**2
            out[3, axis] = -a * c / period**3
        return out

    def compiled_derivatives(self):
        """`derivatives` on the reference's grid in compiled code: (fill_eight, its coefficients). sin and cos come
        from `phase_grid.sin_cos_on_grid`, within a few units in the last place of numpy's."""
        coefficients = []
        for amp, period, sign in ((self.ax, self.tx, -1.0), (self.ay, self.ty, 1.0)):
            coefficients += [sign * amp, 1.0 / period, period, period**2, period**3]
        return fill_eight, np.array(coefficients)

    def as_dict(self):
        return {"type": self.kind, "ax": self.ax, "ay": self.ay, "tx": self.tx, "ty": self.ty}


@njit(cache=True)
def fill_eight(coefficients, spacing, start, count, D):
    """D[order, axis, i] at t = (start + i)·spacing, i < count; coefficients per axis: a, 1/period, period,
    period², period³ (eq. 5.2 and its derivatives, in the operation order of `Eight.derivatives`)."""
    for axis in range(2):
        k = 5 * axis
        a, rate, period = coefficients[k], coefficients[k + 1], coefficients[k + 2]
        period2, period3 = coefficients[k + 3], coefficients[k + 4]
        sin_cos_on_grid(rate, spacing, start, count, D[2, axis], D[3, axis])  # sin, cos of t/period
        for i in range(count):
            s, c = D[2, axis, i], D[3, axis, i]
            D[0, axis, i] = a * s
            D[1, axis, i] = a * c / period
            D[2, axis, i] = -a * s / period2
            D[3, axis, i] = -a * c / period3


TRAJECTORY = TrajectoryType(
    name=Eight.kind,
    cls=Eight,
    parameters=(
        Parameter("ax", "m", 5.0, "amplitude along x", label="a_x", minimum=-1000, maximum=1000),
        Parameter("ay", "m", 10.0, "amplitude along y", label="a_y", minimum=-1000, maximum=1000),
        Parameter("tx", "s", 5.0, "time scale along x", label="t_x", minimum=0.01, maximum=1e4),
        Parameter("ty", "s", 10.0, "time scale along y", label="t_y", minimum=0.01, maximum=1e4),
    ),
    description="x_r = −a_x·sin(t/t_x), y_r = a_y·sin(t/t_y) (eq. 5.2)",
    adjective="eight-shape",
)
