"""Eight shape x_r = −ax·sin(t/tx), y_r = ay·sin(t/ty) (eq. 5.2: ax = 5, tx = 5, ay = 10, ty = 10)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar

import numpy as np
from numba import njit

from wmrlab.core.trajectories.base import Parameter, TrajectoryType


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
        """`derivatives` in compiled code: (fill_eight, its coefficients), the same numbers bit for bit."""
        coefficients = []
        for amp, period, sign in ((self.ax, self.tx, -1.0), (self.ay, self.ty, 1.0)):
            coefficients += [sign * amp, period, period**2, period**3]
        return fill_eight, np.array(coefficients)

    def as_dict(self):
        return {"type": self.kind, "ax": self.ax, "ay": self.ay, "tx": self.tx, "ty": self.ty}


@njit(cache=True)
def fill_eight(coefficients, spacing, start, count, D):
    """D[order, axis, i] at t = (start + i)·spacing, i < count; coefficients per axis: a, period, period², period³
    (eq. 5.2 and its derivatives, in the operation order of `Eight.derivatives`)."""
    for axis in range(2):
        a, period, period2, period3 = (coefficients[4 * axis], coefficients[4 * axis + 1],
                                       coefficients[4 * axis + 2], coefficients[4 * axis + 3])
        for i in range(count):
            phase = float(start + i) * spacing / period
            s, c = math.sin(phase), math.cos(phase)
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
