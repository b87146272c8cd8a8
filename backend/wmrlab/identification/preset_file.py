"""The identified robot as a file: a `[robot]` table that a scenario names as `robot = "myrobot.toml"` (or
pastes), with the log it came from and the fit's figures as comments; with the DC motors' `[actuator]` table
when the log had their currents, and for a velocity-commanded robot with its velocity servo's."""

from __future__ import annotations

import math

from wmrlab.identification.estimates import CONFIDENCE, MEANING
from wmrlab.core.robot import RobotParams
from wmrlab.identification.identification import Identification
from wmrlab.identification.motor_constants import MotorConstants
from wmrlab.identification.servo import ServoEstimate
from wmrlab.identification.velocity_drive import VelocityDrive


def _number(value: float) -> str:
    return repr(float(value)) if math.isfinite(value) else "nan"


def _figures(figures: dict) -> str:
    pose = "-" if figures["rms_pose"] is None else f"{figures['rms_pose']:.4g} m"
    return f"RMS v {figures['rms_v']:.4g} m/s, ω {figures['rms_omega']:.4g} rad/s, pose {pose}"


def preset_text(result: Identification) -> str:
    """The TOML text of the identified robot (see the module's docstring)."""
    log = result.log
    lines = [f"# Identified by `wmrlab identify` from the log {result.source!r}: {log['duration']:.2f} s at "
             f"{log['rate']:.4g} Hz, {log['samples']} samples, {log['gaps']} gaps, {log['outliers']} "
             f"outliers; wheel speeds from its {log['speeds_from']}",
             f"# base robot: {result.base_name or 'a [robot] table'}; {CONFIDENCE:.0%} confidence intervals"]
    for e in result.estimates:
        if e.identified:
            lines.append(f"# {e.name} ({MEANING[e.name]}) = {e.value:.6g} {e.unit}, "
                         f"[{e.low:.6g}, {e.high:.6g}]")
        else:
            lines.append(f"# {e.name} ({MEANING[e.name]}) = {e.value:.6g} {e.unit}: {e.note}")
    lines += [f"# not from this log: {note}" for note in result.notes]
    fit, held = result.fit, result.heldout
    lines.append(f"# fit on the first {fit['samples']} samples ({fit['dynamics']} equations), simulated: "
                 f"{_figures(fit['simulated'])}")
    lines.append(f"# held-out prediction from {held['from']:.2f} s: this robot "
                 f"{_figures(held['identified'])}; the base {_figures(held['base'])}")
    motors = [] if result.motors is None else _motor_lines(result.motors)
    return "\n".join(lines + ["", *_robot_table(result.robot), *motors]) + "\n"


def _motor_lines(motors: MotorConstants) -> list[str]:
    """The DC motors' estimates as comments, and their `[actuator]` table."""
    lines = ["", f"# the wheel motors from the log's currents and voltages; {CONFIDENCE:.0%} confidence "
                 "intervals"]
    for e in motors.estimates:
        found = f"[{e.low:.6g}, {e.high:.6g}]" if e.identified else e.note
        lines.append(f"# {e.name} ({MEANING[e.name]}) = {e.value:.6g} {e.unit}, {found}")
    lines += [f"# {note}" for note in motors.notes]
    lines += ["# robot = \"FILE\" takes the [robot] and [actuator] tables (a scenario's own actuator wins)",
              "[actuator]", 'type = "dc_motor"']
    return lines + [f"{k} = {_number(v)}" for k, v in motors.motor.as_dict().items() if k != "type"]


def _robot_table(p: RobotParams) -> list[str]:
    lines = ["[robot]", f"mass = {_number(p.mass)}", f"inertia = {_number(p.inertia)}",
             f"wheel_radius = {_number(p.wheel_radius)}", f"half_track = {_number(p.half_track)}",
             f"com_offset = {_number(p.com_offset)}"]
    if p.torque_limit is not None:
        lines.append(f"torque_limit = {_number(p.torque_limit)}")
    return lines + [f"wheel_inertia = {_number(p.wheel_inertia)}",
                    f"wheel_friction = [{_number(p.wheel_friction[0])}, {_number(p.wheel_friction[1])}]",
                    f"friction_smoothing = {_number(p.friction_smoothing)}"]


def servo_text(drive: VelocityDrive, servo: ServoEstimate, base: RobotParams, base_name: str) -> str:
    """The TOML text of a velocity-commanded robot: the base's `[robot]` table and the identified velocity
    servo as an `[actuator]` table, with the log and the fit's figures as comments. `robot = "FILE"` takes
    both tables (a scenario's own `actuator` wins)."""
    lags = "; ".join(f"T_{lag.channel} {lag.time_constant:.4g} s [{lag.low:.4g}, {lag.high:.4g}]"
                     for lag in drive.lags)
    held = drive.heldout
    lines = [f"# Identified by `wmrlab identify` from the log {drive.source!r}: a velocity-commanded robot "
             f"(commands and velocities, no wheel torques)",
             f"# base robot: {base_name or 'a [robot] table'} (its [robot] table, unchanged: the log has no "
             f"torques); {CONFIDENCE:.0%} confidence intervals",
             f"# the drive as first-order lags of v and ω: {lags}",
             f"# held-out RMS v {held['lag']['rms_v']:.4g} m/s, ω {held['lag']['rms_omega']:.4g} rad/s "
             f"(an instant drive: {held['instant']['rms_v']:.4g}, {held['instant']['rms_omega']:.4g})",
             f"# speed_time_constant (both wheels' lag) = {servo.time_constant:.6g} s, "
             f"[{servo.low:.6g}, {servo.high:.6g}]"]
    lines += [f"# {note}" for note in servo.notes]
    lines += ["# robot = \"FILE\" takes the [robot] and [actuator] tables (a scenario's own actuator wins)",
              "", *_robot_table(base), "", "[actuator]", 'type = "velocity_servo"',
              f"speed_time_constant = {_number(servo.time_constant)}",
              f"speed_limit = {_number(servo.speed_limit)}",
              f"servo_torque_limit = {_number(servo.servo_torque_limit)}"]
    return "\n".join(lines) + "\n"
