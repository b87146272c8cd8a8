"""`Log.identify(…)`'s result: the identified robot as a scenario's tables, its estimates as a DataFrame, the
residual figure and the robot file, for a torque-driven robot or a velocity-commanded one alike."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from wmrlab.lab.frames import records_frame

if TYPE_CHECKING:
    import pandas as pd
    import plotly.graph_objects as go

    from wmrlab.core.robot import RobotParams
    from wmrlab.identification import Identification, ServoEstimate, VelocityDrive
    from wmrlab.logs import LogSeries

BY_TORQUES = "wheel torques"
BY_SERVO = "velocity servo"


def robot_table(robot: RobotParams) -> dict:
    """A RobotParams as a scenario's `robot` table (wheel_friction a list, no torque_limit if it has none)."""
    table = {**robot.as_dict(), "wheel_friction": [float(part) for part in robot.wheel_friction]}
    return {k: v if isinstance(v, list) else float(v) for k, v in table.items() if v is not None}


@dataclass(frozen=True)
class Identified:
    """A robot identified from its own log, as `Log.identify` returns it.

    Attributes
    ----------
    source : str
        The log's file name.
    base : str
        The base robot's name (a preset's, a robot file's, or "a [robot] table").
    drive : {"wheel torques", "velocity servo"}
        What was identified: a torque-driven robot's body and friction (and its DC motors when the log has
        their currents), or a velocity-commanded robot's servo on the base's body.
    robot : dict
        The identified robot as a scenario's ``robot`` table: ``{**scenario, "robot": identified.robot}``.
    actuator : dict or None
        The identified motors' or velocity servo's ``actuator`` table, None when the log identified neither.
    heldout : dict
        The prediction of the log's held-out end: RMS v, ω, pose and heading of the identified robot and of
        the base (torques), or of the drive's lags and of an instant drive (velocity servo).
    notes : list of str
        What the log could not determine, and what was kept from the base for it.
    identification, drive_lags, servo
        The identification package's own results (`Identification`; or `VelocityDrive` and
        `ServoEstimate`), None where they do not apply.
    """

    source: str
    base: str
    drive: str
    robot: dict
    actuator: dict | None
    heldout: dict
    notes: list[str]
    rows: list[dict] = field(repr=False)
    residuals: dict[str, np.ndarray] = field(repr=False)
    heldout_from: float | None = field(repr=False)
    text: str = field(repr=False)
    identification: Identification | None = field(default=None, repr=False)
    drive_lags: VelocityDrive | None = field(default=None, repr=False)
    servo: ServoEstimate | None = field(default=None, repr=False)

    @property
    def estimates(self) -> pd.DataFrame:
        """The estimates indexed by name: value, its 95 % interval (low, high), unit, whether the log
        identified it, and the note saying why not (then the value is the base's)."""
        return records_frame(self.rows, index="name")

    def plot(self) -> go.Figure:
        """The identified model simulated under the log minus the logged v and ω, over time, the held-out end
        of the log marked."""
        import plotly.graph_objects as go

        from wmrlab.reports.figures.identification import residual_figure

        return go.Figure(residual_figure(self.residuals["t"], self.residuals, self.heldout_from, self.source))

    def robot_file(self) -> str:
        """The TOML text of `wmrlab identify -o`: the `[robot]` table (and `[actuator]`), the log and the
        figures as comments; a scenario file names it as ``robot = "myrobot.toml"``."""
        return self.text

    def __repr__(self) -> str:
        found = ", ".join(f"{r['name']} {r['value']:.6g} {r['unit']}" for r in self.rows if r["identified"])
        return f"Identified({self.source}, {self.drive}, base {self.base}: {found})"


def of_torques(result: Identification) -> Identified:
    """A torque-driven robot's identification (`wmrlab.identification.identify`)."""
    from wmrlab.identification import preset_text

    estimates = result.estimates + (result.motors.estimates if result.motors is not None else [])
    actuator = result.motors.motor.as_dict() if result.motors is not None else None
    return Identified(result.source, result.base_name, BY_TORQUES, robot_table(result.robot), actuator,
                      result.heldout, list(result.notes), [e.as_dict() for e in estimates],
                      result.residuals, result.heldout["from"], preset_text(result), identification=result)


def _servo_rows(drive: VelocityDrive, servo: ServoEstimate) -> list[dict]:
    torque_note, limit_note = servo.notes[0], servo.notes[1]
    row = dict.fromkeys(("name", "meaning", "value", "low", "high", "unit", "identified", "note"))
    rows = [{**row, "name": "speed_time_constant", "meaning": "T_v, both wheels' speed lag",
             "value": servo.time_constant, "low": servo.low, "high": servo.high, "unit": "s",
             "identified": True, "note": ""},
            {**row, "name": "speed_limit", "meaning": "the wheels' largest speed", "value": servo.speed_limit,
             "unit": "rad/s", "identified": servo.speed_limit_from_log, "note": limit_note},
            {**row, "name": "servo_torque_limit", "meaning": "the servo's largest torque",
             "value": servo.servo_torque_limit, "unit": "N·m", "identified": False, "note": torque_note}]
    return rows + [{**row, "name": f"time_constant_{lag.channel}", "meaning": f"{lag.channel} lagging its "
                    "command", "value": lag.time_constant, "low": lag.low, "high": lag.high, "unit": "s",
                    "identified": True, "note": ""} for lag in drive.lags]


def of_servo(series: LogSeries, base_name: str, base: RobotParams, drive: VelocityDrive,
             servo: ServoEstimate, holdout: float) -> Identified:
    """A velocity-commanded robot's identification: the drive's lags and the servo on the base's body; the
    residuals those of the identified servo replaying the log's commands."""
    from wmrlab.identification import command_replay, servo_text

    replayed = command_replay(series, base, servo.actuator())
    residuals = {"t": series.t, "v": replayed.v - series.channels["v"],
                 "omega": replayed.omega - series.channels["omega"]}
    cut = float(series.t[0] + (1.0 - holdout) * (series.t[-1] - series.t[0]))
    notes = [*servo.notes, "the body: the base's (the log has no torques)"]
    return Identified(series.source, base_name, BY_SERVO, robot_table(base), servo.actuator().as_dict(),
                      drive.heldout, notes, _servo_rows(drive, servo), residuals, cut,
                      servo_text(drive, servo, base, base_name), drive_lags=drive, servo=servo)
