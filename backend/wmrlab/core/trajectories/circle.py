"""Circle x_r = R sin(Ωt), y_r = R (1 − cos(Ωt)): starts at the origin heading along +x."""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np
from numba import njit

from wmrlab.core.trajectories.base import Parameter, TrajectoryType
from wmrlab.core.trajectories.phase_grid import sin_cos_on_grid


@dataclass(frozen=True)
class Circle:
    """x_r = R sin(Ωt), y_r = R (1 − cos(Ωt)): starts at the origin heading along +x."""

    radius: float = 2.0
    omega: float = 0.5
    kind: ClassVar[str] = "circle"

    def derivatives(self, t):
        t = np.asarray(t, dtype=float)
        R, W = self.radius, self.omega
        s, c = np.sin(W * t), np.cos(W * t)
        out = np.empty((4, 2, t.size))
        out[0] = [R * s, R * (1 - c)]
        out[1] = [R * W * c, R * W * s]
        out[2] = [-R * W**2 * s, R * W**2 * c]
        out[3] = [-R * W**3 * c, -R * W**3 * s]
        return out

    def compiled_derivatives(self):
        """`derivatives` on the reference's grid in compiled code: (fill_circle, its coefficients). sin and cos
        come from `phase_grid.sin_cos_on_grid`, within a few units in the last place of numpy's."""
        R, W = self.radius, self.omega
        return fill_circle, np.array([R, W, R * W, -R * W**2, R * W**2, -R * W**3])

    def as_dict(self):
        return {"type": self.kind, "radius": self.radius, "omega": self.omega}


@njit(cache=True)
def fill_circle(coefficients, spacing, start, count, D):
    """D[order, axis, i] at t = (start + i)·spacing, i < count; coefficients R, Ω, RΩ, −RΩ², RΩ², −RΩ³ (in the
    operation order of `Circle.derivatives`)."""
    R, W, rw, m_rw2, rw2, m_rw3 = (coefficients[0], coefficients[1], coefficients[2], coefficients[3],
                                   coefficients[4], coefficients[5])
    sin_cos_on_grid(W, spacing, start, count, D[3, 0], D[3, 1])  # sin, cos of Ωt
    for i in range(count):
        s, c = D[3, 0, i], D[3, 1, i]
        D[0, 0, i], D[0, 1, i] = R * s, R * (1.0 - c)
        D[1, 0, i], D[1, 1, i] = rw * c, rw * s
        D[2, 0, i], D[2, 1, i] = m_rw2 * s, rw2 * c
        D[3, 0, i], D[3, 1, i] = m_rw3 * c, m_rw3 * s


TRAJECTORY = TrajectoryType(
    name=Circle.kind,
    cls=Circle,
    parameters=(
        Parameter("radius", "m", 2.0, "radius R", label="radius", minimum=0, maximum=1e4, exclusive_minimum=True),
        Parameter("omega", "rad/s", 0.5, "angular rate Ω", label="Ω", minimum=-50, maximum=50,
                  nonzero="the reference would stand still"),
    ),
    description="x_r = R·sin(Ωt), y_r = R·(1 − cos Ωt)",
    adjective="circular",
)
