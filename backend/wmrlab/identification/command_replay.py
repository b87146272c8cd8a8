"""Replay of a velocity-commanded log: the logged commands (/cmd_vel) as wheel-speed setpoints
(v_c ± L ω_c)/r, clipped at the servo's speed limit, followed by each wheel as the servo's first-order lag
(`servo.servo_speeds`, the lag `identify_servo` fits) from the logged wheel speeds at the start of each run of
valid samples; v, ω and the pose (eq. 3.34) of those wheel speeds against the logged motion.

The servo gives its lag whatever the body, as long as the torques that takes stay within its torque limit:
the torques the simulated response takes on the robot's body model (its inverse dynamics with wheel
inertia and gear friction) are checked against ±servo_torque_limit, and the samples beyond it said (there the
servo is slower than the lag replayed).

`replay_log` chooses: a log with wheel torques replays them (`replay`), else one with commands replays those.
"""

from __future__ import annotations

import numpy as np

from wmrlab.core.motor import Actuator
from wmrlab.core.robot import RobotParams
from wmrlab.errors import SpecError
from wmrlab.identification.motion import motion
from wmrlab.identification.plant import coupling, effective
from wmrlab.identification.replay import Replay, against_log, pose_runs, replay
from wmrlab.identification.servo import require_commands, servo_speeds, wheels
from wmrlab.logs import LogSeries

BY_COMMANDS = "commands (/cmd_vel) through the velocity servo"
MIN_SAMPLES = 20


def _body_torques(robot: RobotParams, v, omega, dv, domega, rigid_body: bool):
    """The wheel torques that give v̇, ω̇ at v, ω on the body model (`plant`'s equations solved for τ)."""
    r, L = robot.wheel_radius, robot.half_track
    mass_v, yaw = effective(robot)
    d, wheel_mass = coupling(robot, rigid_body)
    md = (mass_v - wheel_mass) * d
    total = r * (mass_v * dv - md * omega**2)  # τ'_R + τ'_L
    difference = r * (yaw * domega + md * omega * v) / L  # τ'_R − τ'_L
    c, b = robot.wheel_friction
    eps = robot.friction_smoothing
    speeds = (v + L * omega) / r, (v - L * omega) / r
    return [0.5 * (total + sign * difference) + c * np.tanh(s / eps) + b * s
            for sign, s in zip((1.0, -1.0), speeds)]


def _torque_note(robot: RobotParams, servo: Actuator, speeds, accelerations, known, rigid_body) -> str:
    r, L = robot.wheel_radius, robot.half_track
    (sr, sl), (ar, al) = speeds, accelerations
    v, omega = r * (sr + sl) / 2, r * (sr - sl) / (2 * L)
    dv, domega = r * (ar + al) / 2, r * (ar - al) / (2 * L)
    tau = np.abs(np.array(_body_torques(robot, v, omega, dv, domega, rigid_body)))[:, known]
    limit = servo.servo_torque_limit
    beyond = int(np.any(tau > limit, axis=0).sum())
    peak = f"peak |τ| {float(tau.max()):.4g} N·m" if tau.size else "no samples"
    if not beyond:
        return f"the torques this response takes on the body model: {peak}, within the servo's ±{limit:g} N·m"
    return (f"the torques this response takes on the body model exceed the servo's ±{limit:g} N·m at "
            f"{beyond} samples ({peak}): there the servo is slower than the lag replayed")


def command_replay(series: LogSeries, robot: RobotParams, servo: Actuator,
                   rigid_body: bool = False) -> Replay:
    """Simulate `servo` on `robot` under the log's commands (see the module's docstring); the torque check as
    a rigid body with `rigid_body` (`plant`)."""
    require_commands(series)
    if not servo.is_servo:
        raise SpecError("actuator.type", servo.type, "a command replay needs a velocity_servo")
    t = series.t
    (set_r, speed_r, valid_r), (set_l, speed_l, valid_l) = wheels(series, robot)
    valid = valid_r & valid_l
    if valid.sum() < MIN_SAMPLES:
        raise SpecError("log", series.source, f"has {int(valid.sum())} samples with both the commands and "
                                              f"the measured speeds; at least {MIN_SAMPLES} are needed")
    time_constant, limit = servo.speed_time_constant, servo.speed_limit
    sim_r = servo_speeds(t, set_r, speed_r, valid, time_constant, limit)
    sim_l = servo_speeds(t, set_l, speed_l, valid, time_constant, limit)
    # the lag's own rates at the samples, dφ̇/dt = (φ̇* − φ̇)/T_v
    accelerations = [(np.clip(u, -limit, limit) - s) / time_constant
                     for u, s in ((set_r, sim_r), (set_l, sim_l))]
    r, L = robot.wheel_radius, robot.half_track
    v, omega = r * (sim_r + sim_l) / 2, r * (sim_r - sim_l) / (2 * L)
    logged_pose = (np.column_stack([series.channels[c] for c in ("x", "y", "theta")])
                   if series.has("x", "y", "theta") else None)
    pose = pose_runs(float(t[1] - t[0]), v, omega, valid, logged_pose, robot.com_offset)
    note = _torque_note(robot, servo, (sim_r, sim_l), accelerations, valid, rigid_body)
    return against_log(t, v, omega, pose, r * (speed_r + speed_l) / 2, r * (speed_r - speed_l) / (2 * L),
                       logged_pose, BY_COMMANDS, (note,))


def replay_log(series: LogSeries, robot: RobotParams, servo: Actuator, rigid_body: bool = False) -> Replay:
    """The replay a log allows: its wheel torques through `robot`'s model if it has them, else its commands
    through `servo` (`command_replay`); a SpecError naming what is missing when it has neither."""
    if series.has("tau_r", "tau_l"):
        return replay(motion(series, robot), robot, rigid_body)
    if series.has("v_c", "omega_c"):
        return command_replay(series, robot, servo, rigid_body)
    raise SpecError("log", series.source, "has neither wheel torques (the effort of both wheel joints in "
                                          "/joint_states) nor commands (/cmd_vel): nothing to drive a replay")
