"""Refinement by simulation error: the logged wheel torques driven through the whole model
(`plant.velocities`) from the logged velocities at the start of each segment (a run of valid samples, at most
SEGMENT_SECONDS long), and the parameters moved (scipy.optimize.least_squares from the equations' fit) to
bring the simulated v and ω closest to the logged ones.

Reported beside the equations' fit, not in its place (see `identification`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import optimize

from wmrlab.identification.motion import Motion, runs
from wmrlab.identification.plant import velocities

SEGMENT_SECONDS = 10.0
MIN_SEGMENT = 20  # samples


@dataclass(frozen=True)
class Refined:
    values: np.ndarray
    cost: float  # RMS of the scaled simulation error
    start_cost: float  # the same with the equations' fit


def segments(m: Motion, seconds: float = SEGMENT_SECONDS) -> list[tuple[int, int]]:
    """(start, stop) of the segments simulated, each within one run of valid samples."""
    longest = max(MIN_SEGMENT, int(round(seconds / m.dt)))
    out = []
    for start, stop in runs(m.valid):
        out += [(a, min(a + longest, stop)) for a in range(start, stop, longest)
                if min(a + longest, stop) - a >= MIN_SEGMENT]
    return out


def simulation_error(theta: np.ndarray, m: Motion, parts, eps: float, r: float, L: float,
                     scales: tuple[float, float], coupling: tuple[float, float] = (0.0, 0.0)) -> np.ndarray:
    """(v_sim − v)/scale_v and (ω_sim − ω)/scale_ω over every segment, its first sample left out."""
    out = []
    for a, b in parts:
        v, w = velocities(m.dt, m.tau_r[a:b], m.tau_l[a:b], m.v[a], m.omega[a], theta[0], theta[1], theta[2],
                          theta[3], eps, r, L, *coupling)
        out += [(v[1:] - m.v[a + 1:b]) / scales[0], (w[1:] - m.omega[a + 1:b]) / scales[1]]
    return np.concatenate(out)


def refine(m: Motion, start: np.ndarray, free: np.ndarray, eps: float, r: float, L: float,
           coupling: tuple[float, float] = (0.0, 0.0)) -> Refined | None:
    """The simulation-error fit from `start` over the `free` entries (`coupling` as `plant.velocities`);
    None without a segment to simulate."""
    parts = segments(m)
    if not parts:
        return None
    scales = (float(np.nanstd(m.v[m.valid])) or 1.0, float(np.nanstd(m.omega[m.valid])) or 1.0)

    def residuals(x):
        theta = start.copy()
        theta[free] = x
        return simulation_error(theta, m, parts, eps, r, L, scales, coupling)

    first = residuals(start[free])
    lower = np.array([1e-9, 1e-9, 0.0, 0.0])[free]
    solved = optimize.least_squares(residuals, start[free], bounds=(lower, np.inf), x_scale="jac",
                                    method="trf")
    theta = start.copy()
    theta[free] = solved.x
    return Refined(theta, float(np.sqrt(np.mean(solved.fun**2))), float(np.sqrt(np.mean(first**2))))
