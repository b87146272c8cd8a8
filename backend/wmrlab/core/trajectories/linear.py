"""Straight line x_r = vx·t, y_r = vy·t (eq. 5.1: vx = 1, vy = 2)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np
from numba import njit

from wmrlab.core.trajectories.base import Parameter, TrajectoryType


@dataclass(frozen=True)
class Linear:
    """x_r = vx·t, y_r = vy·t (eq. 5.1: vx = 1, vy = 2)."""

    vx: float = 1.0
    vy: float = 2.0
    kind: ClassVar[str] = "linear"

    def derivatives(self, t):
        t = np.asarray(t, dtype=float)
        out = np.zeros((4, 2, t.size))
        out[0] = [self.vx * t, self.vy * t]
        out[1, 0], out[1, 1] = self.vx, self.vy
        return out

    def compiled_derivatives(self):
        """`derivatives` in compiled code: (fill_linear, its coefficients), the same numbers bit for bit."""
        return fill_linear, np.array([self.vx, self.vy])

    def as_dict(self):
        return {"type": self.kind, "vx": self.vx, "vy": self.vy}


@njit(cache=True)
def fill_linear(coefficients, spacing, start, count, D):
    """D[order, axis, i] at t = (start + i)·spacing, i < count (eq. 5.1: constant velocity)."""
    for axis in range(2):
        velocity = coefficients[axis]
        for i in range(count):
            D[0, axis, i] = velocity * (float(start + i) * spacing)
            D[1, axis, i] = velocity
            D[2, axis, i] = 0.0
            D[3, axis, i] = 0.0


TRAJECTORY = TrajectoryType(
    name=Linear.kind,
    cls=Linear,
    parameters=(
        Parameter("vx", "m/s", 1.0, "velocity along x", label="v_x", minimum=-50, maximum=50),
        Parameter("vy", "m/s", 2.0, "velocity along y", label="v_y", minimum=-50, maximum=50),
    ),
    description="x_r = v_x·t, y_r = v_y·t (eq. 5.1)",
    adjective="linear",
)
