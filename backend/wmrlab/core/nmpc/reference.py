"""The reference at the NMPC's prediction nodes: (x_r, y_r, θ_r, v_r, ω_r) from the trajectory's
derivatives."""

from __future__ import annotations

import numpy as np

from wmrlab.core.trajectories import Trajectory


def reference_rows(trajectory: Trajectory, times: np.ndarray, heading: float) -> np.ndarray:
    """Rows (x_r, y_r, θ_r, v_r, ω_r) at `times` (eqs. 4.1–4.4): θ_r = atan2(ẏ_r, ẋ_r), v_r = |ṗ_r|,
    ω_r = (ẋ_r ÿ_r − ẏ_r ẍ_r)/v_r²; where the reference stands still its heading is `heading` and ω_r = 0."""
    D = trajectory.derivatives(np.asarray(times, dtype=float))
    (x, y), (dx, dy), (ddx, ddy) = D[0], D[1], D[2]
    speed2 = dx * dx + dy * dy
    moving = speed2 > 1e-18
    theta = np.where(moving, np.arctan2(dy, dx), heading)
    omega = np.where(moving, (dx * ddy - dy * ddx) / np.where(moving, speed2, 1.0), 0.0)
    return np.stack([x, y, theta, np.sqrt(speed2), omega], axis=1)
