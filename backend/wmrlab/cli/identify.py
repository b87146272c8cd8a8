"""`wmrlab identify LOG --robot NAME -o myrobot.toml` and `wmrlab replay LOG --robot NAME`: a torque-driven
robot's parameters from its own log, and how well a robot's model reproduces a log."""

from __future__ import annotations

import json
from pathlib import Path

import typer

from wmrlab.cli.log_options import CMD_VEL, JOINT_STATES, LOG, MOTOR_STATES, ODOM, WHEELS, log_topics
from wmrlab.cli.output import emit, format_table, write_output

ROBOT = typer.Option("thesis", "--robot", "-r", help="The base robot: a preset's name (`wmrlab robots`) or a "
                     "robot file (.toml or .json with a [robot] table, as `wmrlab identify -o` writes).")

RIGID_BODY = typer.Option(False, "--rigid-body", help="Use the rigid body's equations, with the terms "
                          "m d ω² and m d ω v that wmrlab's model leaves out: for a robot whose centre of "
                          "mass is off its axle, as MuJoCo's plant simulates it (a log of "
                          "`[plant] engine = \"mujoco\"`).")


def _figures_row(label: str, figures: dict) -> list:
    return [label, figures["rms_v"], figures["rms_omega"], figures["rms_pose"], figures["rms_theta"],
            figures["samples"]]


def _report(result) -> str:
    rows = [[e.name, e.value, e.low, e.high, e.unit, "" if e.identified else e.note]
            for e in result.estimates]
    lines = [f"{result.source}: {result.log['duration']:.2f} s at {result.log['rate']:.4g} Hz, "
             f"{result.log['gaps']} gaps, {result.log['outliers']} outliers; base robot {result.base_name}",
             "",
             format_table(["parameter", "value", "95 % low", "95 % high", "unit", "note"], rows), ""]
    lines += [f"not from this log: {note}" for note in result.notes]
    if result.fit["saturated_samples"]:
        lines.append(f"left out of the fit: {result.fit['saturated_samples']} samples at the base's "
                     "torque limit")
    held = result.heldout
    refined = result.refinement
    rows = [_figures_row("fit (simulated)", result.fit["simulated"]),
            _figures_row("held-out, identified", held["identified"]),
            _figures_row("held-out, base", held["base"])]
    if refined.get("heldout"):
        rows.append(_figures_row("held-out, refined", refined["heldout"]))
    lines += ["", f"prediction (held-out from {held['from']:.2f} s):",
              format_table(["", "RMS v m/s", "RMS ω rad/s", "RMS pose m", "RMS θ rad", "samples"], rows)]
    if refined.get("values"):
        values = ", ".join(f"{k} {v:.6g}" for k, v in refined["values"].items())
        lines += ["", f"refinement by simulation error (reported, not adopted): {values}; simulation error "
                      f"{refined['simulation_error_before']:.4g} → {refined['simulation_error_after']:.4g}"]
    if result.motors is not None:
        rows = [[e.name, e.value, e.low, e.high, e.unit, "" if e.identified else e.note]
                for e in result.motors.estimates]
        motor = result.motors.motor
        lines += ["", "wheel motors (from the log's currents and voltages):",
                  format_table(["parameter", "value", "95 % low", "95 % high", "unit", "note"], rows),
                  f"as [actuator] dc_motor: torque_constant {motor.torque_constant:.6g} N·m/A, "
                  f"back_emf_constant {motor.back_emf_constant:.6g} V·s/rad at gear_ratio "
                  f"{motor.gear_ratio:.6g}",
                  *(f"not from this log: {note}" for note in result.motors.notes)]
    return "\n".join(lines)


def identify_command(log: Path = LOG, robot: str = ROBOT,
                     output: Path | None = typer.Option(
                         None, "--output", "-o",
                         help="Write the identified robot to this file (TOML; use it as robot = \"FILE\")."),
                     holdout: float = typer.Option(
                         0.3, "--holdout",
                         help="The last fraction of the log kept out of the fit and predicted."),
                     joint_states: str = JOINT_STATES, odom: str = ODOM, cmd_vel: str = CMD_VEL,
                     wheels: str = WHEELS, motor_states: str = MOTOR_STATES,
                     rigid_body: bool = RIGID_BODY,
                     as_json: bool = typer.Option(False, "--json", help="Print the result as JSON.")) -> None:
    """Identify a torque-driven robot from its log: the effective mass m + 2 J_w/r², the effective yaw inertia
    and the wheels' Coulomb and viscous friction, with 95 % confidence intervals, by least squares on the
    equations of motion; what the log cannot separate is said and kept at the base robot's value. Prints the
    fit and the prediction of the held-out end of the log (identified against base robot). A log with
    commands and velocities but no wheel torques gives the drive's time constants and limits instead, and
    with -o the base robot with that drive as a velocity servo ([actuator] type = "velocity_servo"). A log
    with the motors' currents (and voltages) gives their constants too (the preset's motor kept for the gear
    ratio and the limits), and with -o their [actuator] table (type = "dc_motor")."""
    from wmrlab.identification import identify, preset_text
    from wmrlab.logs import read_log
    from wmrlab.scenario.base_robot import base_motor, base_robot

    name, base = base_robot(robot, "--robot")
    series = read_log(log, log_topics(joint_states, odom, cmd_vel, wheels, motor_states))
    if not series.has("tau_r", "tau_l") and series.has("v_c", "omega_c", "v", "omega"):
        _velocity_drive(series, (name, base), holdout, output, as_json)
        return
    result = identify(series, base, name, holdout, rigid_body, base_motor(name))
    if output is not None:
        write_output(output, preset_text(result))
    emit(json.dumps(result.as_dict(), indent=2) if as_json else _report(result))


def _velocity_drive(series, base, holdout: float, output, as_json: bool) -> None:
    """A log without wheel torques but with commands and velocities: the drive's lags and limits, and with
    `output` the base robot with the identified velocity servo."""
    from wmrlab.identification import identify_servo, identify_velocity_drive, servo_text
    from wmrlab.scenario.base_robot import base_servo

    name, robot = base
    drive = identify_velocity_drive(series, holdout)
    servo = identify_servo(series, robot, base_servo(name, "--robot"), holdout)
    if output is not None:
        write_output(output, servo_text(drive, servo, robot, name))
    if as_json:
        emit(json.dumps({**drive.as_dict(), "servo": servo.as_dict()}, indent=2))
        return
    rows = [[lag.channel, lag.time_constant, lag.low, lag.high, lag.peak, lag.peak_rate]
            for lag in drive.lags]
    held = drive.heldout
    emit("\n".join([f"{drive.source}: no wheel torques; the drive as first-order lags of its commands", "",
                    format_table(["channel", "T s", "95 % low", "95 % high", "peak |x|", "peak |ẋ| /s"],
                                 rows), "",
                    f"held-out RMS v {held['lag']['rms_v']:.4g} m/s, ω {held['lag']['rms_omega']:.4g} rad/s "
                    f"(an instant drive: {held['instant']['rms_v']:.4g}, "
                    f"{held['instant']['rms_omega']:.4g})", "",
                    f"velocity servo: speed_time_constant {servo.time_constant:.4g} s "
                    f"[{servo.low:.4g}, {servo.high:.4g}], speed_limit {servo.speed_limit:.4g} rad/s, "
                    f"servo_torque_limit {servo.servo_torque_limit:.4g} N·m",
                    *(f"  {note}" for note in servo.notes)]))


def replay_command(log: Path = LOG, robot: str = ROBOT, joint_states: str = JOINT_STATES, odom: str = ODOM,
                   cmd_vel: str = CMD_VEL, wheels: str = WHEELS, rigid_body: bool = RIGID_BODY,
                   as_json: bool = typer.Option(False, "--json", help="Print the figures as JSON.")) -> None:
    """Drive a log through a robot's model from the logged state and compare with the logged motion: RMS of v,
    ω, the pose and the heading (how wrong the model is). A log with wheel torques drives the body model with
    them; one with commands (/cmd_vel) and no torques drives the robot's velocity servo (a robot file's
    [actuator] table, else the preset's servo, else wmrlab's assumed one)."""
    from wmrlab.identification import replay_log
    from wmrlab.identification.replay import BY_TORQUES
    from wmrlab.logs import read_log
    from wmrlab.scenario.base_robot import base_robot, base_servo

    name, params = base_robot(robot, "--robot")
    series = read_log(log, log_topics(joint_states, odom, cmd_vel, wheels))
    servo = base_servo(robot, "--robot")
    result = replay_log(series, params, servo, rigid_body)
    figures = result.figures()
    by_servo = result.driven_by != BY_TORQUES
    if as_json:
        extra = {"servo": servo.as_dict()} if by_servo else {}
        emit(json.dumps({"robot": name, "driven_by": result.driven_by, **figures, **extra,
                         "notes": list(result.notes)}, indent=2))
        return
    lines = [f"driven by: {result.driven_by}"]
    if by_servo:
        lines[0] += (f" (T_v {servo.speed_time_constant:.4g} s, speed_limit {servo.speed_limit:.4g} rad/s, "
                     f"servo_torque_limit {servo.servo_torque_limit:.4g} N·m)")
    lines += ["", format_table(["robot", "RMS v m/s", "RMS ω rad/s", "RMS pose m", "RMS θ rad", "samples"],
                               [_figures_row(name, figures)]), *result.notes]
    emit("\n".join(lines))
