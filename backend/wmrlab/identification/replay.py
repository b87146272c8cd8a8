"""Replay: a log's wheel torques simulated through a robot's model from the logged state at the start of each
run of valid samples, against the logged motion (RMS of v, ω, the pose and the heading). A log of commands
without torques replays through the robot's velocity servo instead (`command_replay`)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from wmrlab.core.robot import RobotParams
from wmrlab.identification.motion import Motion, runs
from wmrlab.identification.plant import coupling, effective, poses, velocities

BY_TORQUES = "wheel torques"


@dataclass(frozen=True)
class Replay:
    """The simulated v, ω and pose on the log's time base (NaN where the log is not valid) and the RMS of
    their errors [m/s, rad/s, m, rad] (pose and heading None without odometry poses); what drove the model
    and what the replay could not model (`notes`)."""

    t: np.ndarray
    v: np.ndarray
    omega: np.ndarray
    pose: np.ndarray
    rms_v: float
    rms_omega: float
    rms_pose: float | None
    rms_theta: float | None
    samples: int
    driven_by: str = BY_TORQUES
    notes: tuple[str, ...] = ()

    def figures(self) -> dict:
        return {"rms_v": self.rms_v, "rms_omega": self.rms_omega, "rms_pose": self.rms_pose,
                "rms_theta": self.rms_theta, "samples": self.samples}


def _rms(error: np.ndarray) -> float | None:
    error = error[np.isfinite(error)]
    return float(np.sqrt(np.mean(error**2))) if error.size else None


def against_log(t, v, omega, pose, logged_v, logged_omega, logged_pose, driven_by: str = BY_TORQUES,
                notes: tuple[str, ...] = ()) -> Replay:
    """The Replay of simulated v, ω and pose (NaN where not simulated) against the logged ones (logged_pose
    None without odometry poses)."""
    rms_pose = rms_theta = None
    if logged_pose is not None:
        rms_pose = _rms(np.hypot(pose[:, 0] - logged_pose[:, 0], pose[:, 1] - logged_pose[:, 1]))
        rms_theta = _rms(pose[:, 2] - logged_pose[:, 2])
    return Replay(t, v, omega, pose, _rms(v - logged_v), _rms(omega - logged_omega), rms_pose, rms_theta,
                  int(np.isfinite(v).sum()), driven_by, tuple(notes))


def pose_runs(dt: float, v, omega, valid, logged_pose, d: float) -> np.ndarray:
    """The pose under v, ω from the logged pose at the start of each run of `valid` samples (NaN elsewhere,
    and on a run that starts without a logged pose)."""
    pose = np.full((v.size, 3), np.nan)
    if logged_pose is None:
        return pose
    for a, b in runs(valid):
        if b - a >= 2 and np.isfinite(logged_pose[a]).all():
            pose[a:b] = poses(dt, v[a:b], omega[a:b], logged_pose[a], d)
    return pose


def replay(m: Motion, robot: RobotParams, rigid_body: bool = False) -> Replay:
    """Simulate `robot` under the log's torques (see the module's docstring); as a rigid body with
    `rigid_body` (`plant`)."""
    mass_v, yaw = effective(robot)
    coulomb, viscous = robot.wheel_friction
    n = m.t.size
    v, w = np.full(n, np.nan), np.full(n, np.nan)
    simulated = np.zeros(n, dtype=bool)
    for a, b in runs(m.valid):
        if b - a < 2:
            continue
        v[a:b], w[a:b] = velocities(m.dt, m.tau_r[a:b], m.tau_l[a:b], m.v[a], m.omega[a], mass_v, yaw,
                                    coulomb, viscous, robot.friction_smoothing, robot.wheel_radius,
                                    robot.half_track, *coupling(robot, rigid_body))
        simulated[a:b] = True
    pose = pose_runs(m.dt, v, w, simulated, m.pose, robot.com_offset)
    return against_log(m.t, v, w, pose, m.v, m.omega, m.pose)
