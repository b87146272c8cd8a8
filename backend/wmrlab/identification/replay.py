"""Replay: a log's wheel torques simulated through a robot's model from the logged state at the start of each
run of valid samples, against the logged motion (RMS of v, ω, the pose and the heading)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from wmrlab.core.robot import RobotParams
from wmrlab.identification.motion import Motion, runs
from wmrlab.identification.plant import coupling, effective, poses, velocities


@dataclass(frozen=True)
class Replay:
    """The simulated v, ω and pose on the log's time base (NaN where the log is not valid) and the RMS of
    their errors [m/s, rad/s, m, rad] (pose and heading None without odometry poses)."""

    t: np.ndarray
    v: np.ndarray
    omega: np.ndarray
    pose: np.ndarray
    rms_v: float
    rms_omega: float
    rms_pose: float | None
    rms_theta: float | None
    samples: int

    def figures(self) -> dict:
        return {"rms_v": self.rms_v, "rms_omega": self.rms_omega, "rms_pose": self.rms_pose,
                "rms_theta": self.rms_theta, "samples": self.samples}


def replay(m: Motion, robot: RobotParams, rigid_body: bool = False) -> Replay:
    """Simulate `robot` under the log's torques (see the module's docstring); as a rigid body with
    `rigid_body` (`plant`)."""
    mass_v, yaw = effective(robot)
    coulomb, viscous = robot.wheel_friction
    n = m.t.size
    v, w, pose = np.full(n, np.nan), np.full(n, np.nan), np.full((n, 3), np.nan)
    for a, b in runs(m.valid):
        if b - a < 2:
            continue
        v[a:b], w[a:b] = velocities(m.dt, m.tau_r[a:b], m.tau_l[a:b], m.v[a], m.omega[a], mass_v, yaw,
                                    coulomb, viscous, robot.friction_smoothing, robot.wheel_radius,
                                    robot.half_track, *coupling(robot, rigid_body))
        if m.pose is not None and np.isfinite(m.pose[a]).all():
            pose[a:b] = poses(m.dt, v[a:b], w[a:b], m.pose[a], robot.com_offset)
    known = np.isfinite(v)

    def rms(error):
        error = error[np.isfinite(error)]
        return float(np.sqrt(np.mean(error**2))) if error.size else None

    rms_pose = rms_theta = None
    if m.pose is not None:
        rms_pose = rms(np.hypot(pose[:, 0] - m.pose[:, 0], pose[:, 1] - m.pose[:, 1]))
        rms_theta = rms(pose[:, 2] - m.pose[:, 2])
    return Replay(m.t, v, w, pose, rms(v - m.v), rms(w - m.omega), rms_pose, rms_theta, int(known.sum()))
