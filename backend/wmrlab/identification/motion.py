"""The motion a log shows, in the model's terms: wheel speeds, body velocities, wheel torques and the pose, on
the log's time base, with where all of them are known.

Wheel speeds come from `/joint_states` when the log has them, v = r (φ̇_R + φ̇_L)/2 and
ω = r (φ̇_R − φ̇_L)/(2L), else from the odometry's twist, φ̇_{R,L} = (v ± L ω)/r; with the base robot's r and
L either way.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from wmrlab.core.robot import RobotParams
from wmrlab.errors import SpecError
from wmrlab.logs import LogSeries


@dataclass(frozen=True)
class Motion:
    """Arrays on the log's time base; `valid` where all of v, ω, the wheel speeds and torques are known."""

    t: np.ndarray
    v: np.ndarray
    omega: np.ndarray
    speed_r: np.ndarray
    speed_l: np.ndarray
    tau_r: np.ndarray
    tau_l: np.ndarray
    pose: np.ndarray | None  # (n, 3) x, y, θ where the log has them
    valid: np.ndarray
    speeds_from: str

    @property
    def dt(self) -> float:
        return float(self.t[1] - self.t[0])

    def part(self, keep: np.ndarray) -> Motion:
        """The samples where `keep` (a contiguous range) holds."""
        pose = None if self.pose is None else self.pose[keep]
        return Motion(self.t[keep], self.v[keep], self.omega[keep], self.speed_r[keep], self.speed_l[keep],
                      self.tau_r[keep], self.tau_l[keep], pose, self.valid[keep], self.speeds_from)


def motion(series: LogSeries, robot: RobotParams) -> Motion:
    """The motion of `series` with `robot`'s wheel radius and half track; a SpecError when the log has no
    wheel torques or no velocities."""
    if not series.has("tau_r", "tau_l"):
        raise SpecError("log", series.source, "has no wheel torques (the effort of both wheel joints in "
                        "/joint_states): wmrlab identifies torque-driven robots from them")
    r, L = robot.wheel_radius, robot.half_track
    if series.has("phi_dot_r", "phi_dot_l"):
        speed_r, speed_l = series.channels["phi_dot_r"], series.channels["phi_dot_l"]
        v, omega, source = r * (speed_r + speed_l) / 2, r * (speed_r - speed_l) / (2 * L), "joint velocities"
    elif series.has("v", "omega"):
        v, omega = series.channels["v"], series.channels["omega"]
        speed_r, speed_l, source = (v + L * omega) / r, (v - L * omega) / r, "odometry twist"
    else:
        raise SpecError("log", series.source,
                        "has neither the wheel joints' velocities nor the odometry's twist")
    tau_r, tau_l = series.channels["tau_r"], series.channels["tau_l"]
    pose = (np.column_stack([series.channels[c] for c in ("x", "y", "theta")])
            if series.has("x", "y", "theta") else None)
    valid = np.isfinite(v) & np.isfinite(omega) & np.isfinite(tau_r) & np.isfinite(tau_l)
    if valid.sum() < 20:
        raise SpecError("log", series.source,
                        f"has {int(valid.sum())} samples with both velocities and torques; at least 20 are "
                        "needed")
    return Motion(series.t, v, omega, speed_r, speed_l, tau_r, tau_l, pose, valid, source)


def runs(valid: np.ndarray) -> list[tuple[int, int]]:
    """(start, stop) of each run of consecutive valid samples."""
    edges = np.diff(np.concatenate([[0], valid.astype(np.int8), [0]]))
    return list(zip(np.flatnonzero(edges == 1).tolist(), np.flatnonzero(edges == -1).tolist()))
