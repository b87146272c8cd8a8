"""`wmrlab.log(…)`: a robot's own log as a run's time series, summarised, identified, replayed and drawn
beside simulated runs."""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from wmrlab.errors import SpecError
from wmrlab.lab.identified import Identified

if TYPE_CHECKING:
    import pandas as pd
    import plotly.graph_objects as go

    from wmrlab.lab.simulation import FigureKind
    from wmrlab.logs import LogSeries, LogTopics
    from wmrlab.reports.figures.runs import FigureRun

WHEELS = ("wheel_right_joint", "wheel_left_joint")
# the channels a log needs for each figure of `plot` (any of them; the others are drawn as gaps)
FIGURE_CHANNELS = {"path": ("x", "y"), "velocities": ("v", "omega", "v_c", "omega_c"),
                   "torques": ("tau_r", "tau_l"), "machine": ("i_r", "i_l", "u_r", "u_l")}


@dataclass(frozen=True)
class Log:
    """A robot's log on one time base, as `log` returns it.

    Attributes
    ----------
    series : LogSeries
        The channels as read (`wmrlab.logs`), NaN inside a gap or around an outlier, never filled.
    topics : LogTopics
        The topics and wheel joints it was read with.
    path : Path
        The file (or rosbag2 directory) it was read from.
    """

    series: LogSeries
    topics: LogTopics
    path: Path

    @property
    def source(self) -> str:
        """The log's file name."""
        return self.series.source

    @property
    def channels(self) -> tuple[str, ...]:
        """The channels the log has, named as a run's (``x``, ``v``, ``tau_r``, …)."""
        return tuple(self.series.channels)

    def channel(self, name: str) -> np.ndarray:
        """One channel (``t`` too) on the log's time base; an unknown name is a SpecError listing the rest."""
        return self.series.column(name)

    def to_pandas(self) -> pd.DataFrame:
        """A DataFrame indexed by `t` [s] from the log's start, one column per channel, units in
        `.attrs["units"]` and the file's name in `.attrs["source"]` (as `Simulation.to_pandas`)."""
        from wmrlab.lab.frames import pandas

        pandas()  # MissingExtraError naming the extra when pandas is not installed
        return self.series.to_pandas()

    @cached_property
    def summary(self) -> dict:
        """What `wmrlab log inspect --json` reports: the topics (type, messages, rate, span), the duration,
        the channels read and their topics, the rate, the gaps, the outliers and what the log is good for."""
        from wmrlab.logs import inspect_log

        return inspect_log(self.path, self.topics).as_dict()

    def identify(self, robot: str | Mapping = "thesis", holdout: float = 0.3, rigid_body: bool = False
                 ) -> Identified:
        """Identify the logged robot, as `wmrlab identify` does.

        A log with wheel torques gives the effective mass and yaw inertia and the wheels' friction (and, with
        the motors' currents, their constants); one with commands and velocities but no torques gives the
        drive's lags and the base robot's velocity servo.

        Parameters
        ----------
        robot : str or Mapping
            The base robot: a preset's name (``"turtlebot3_burger"``), a robot file (.toml or .json with a
            ``[robot]`` table) or a ``robot`` table; what the log cannot give is kept at its values.
        holdout : float
            The last fraction of the log kept out of the fit and predicted (0 < holdout < 1).
        rigid_body : bool
            Use the rigid body's terms m d ω² and m d ω v, for a centre of mass off the axle (a MuJoCo log).

        Returns
        -------
        Identified
            ``.robot`` (a scenario's robot table), ``.actuator``, ``.estimates``, ``.heldout``, ``.plot()``
            and ``.robot_file()``.

        Raises
        ------
        SpecError
            Naming the field: an unknown robot, a holdout outside (0, 1), a log without what is needed.

        Examples
        --------
        >>> import wmrlab
        >>> run = wmrlab.simulate({"controller": "bsc", "gains": {"k1": 5.0, "k2": 5.0}, "duration": 5.0,
        ...                        "trajectory": {"type": "eight"}, "plant": {"mass": 132.0}})
        >>> run.to_pandas()[["v", "omega", "tau_r", "tau_l"]].iloc[::10].to_csv("robot.csv")
        >>> identified = wmrlab.log("robot.csv").identify("thesis")
        >>> round(identified.estimates.loc["effective_mass", "value"])
        132
        >>> bigger = wmrlab.simulate({"controller": "bsc", "duration": 1.0, "robot": identified.robot})
        """
        from wmrlab.identification import identify, identify_servo, identify_velocity_drive
        from wmrlab.lab.identified import of_servo, of_torques
        from wmrlab.scenario.base_robot import base_motor, base_robot, base_servo

        if isinstance(holdout, bool) or not isinstance(holdout, (int, float)) or not 0 < holdout < 1:
            raise SpecError("holdout", holdout, "allowed: a fraction 0 < holdout < 1")
        name, base = base_robot(robot)
        series = self.series
        if not series.has("tau_r", "tau_l") and series.has("v_c", "omega_c", "v", "omega"):  # as the CLI
            drive = identify_velocity_drive(series, holdout)
            servo = identify_servo(series, base, base_servo(robot), holdout)
            return of_servo(series, name, base, drive, servo, holdout)
        return of_torques(identify(series, base, name, holdout, bool(rigid_body), base_motor(robot)))

    def replay(self, robot: str | Mapping | Identified = "thesis", rigid_body: bool = False) -> dict:
        """Drive the log through a robot's model from the logged state, as `wmrlab replay --json` does: its
        wheel torques through the body model, or (without torques) its commands through the robot's velocity
        servo.

        Parameters
        ----------
        robot : str or Mapping or Identified
            A preset's name, a robot file, a ``robot`` table, or an identification (its robot, and its
            velocity servo if it identified one).
        rigid_body : bool
            Use the rigid body's terms (see `identify`).

        Returns
        -------
        dict
            ``robot``, ``driven_by``, RMS ``rms_v`` [m/s], ``rms_omega`` [rad/s], ``rms_pose`` [m] and
            ``rms_theta`` [rad] (None without logged poses), ``samples``, ``notes``; and the ``servo`` it
            ran, if any.
        """
        from wmrlab.identification import replay_log
        from wmrlab.identification.replay import BY_TORQUES
        from wmrlab.scenario.base_robot import base_robot, base_servo

        if isinstance(robot, Identified):
            name, params = f"identified from {robot.source}", base_robot(robot.robot)[1]
            servo = robot.servo.actuator() if robot.servo is not None else base_servo(robot.robot)
        else:
            name, params = base_robot(robot)
            servo = base_servo(robot)
        result = replay_log(self.series, params, servo, bool(rigid_body))
        extra = {} if result.driven_by == BY_TORQUES else {"servo": servo.as_dict()}
        return {"robot": name, "driven_by": result.driven_by, **result.figures(), **extra,
                "notes": list(result.notes)}

    def plot(self, kind: FigureKind = "velocities", *others) -> go.Figure:
        """A figure of this log, and of `others` (runs or logs) beside it (see `plot`)."""
        from wmrlab.lab.simulation import plot

        return plot([self, *others], kind)

    def _figure_run(self, number: int, kind: str) -> FigureRun:
        """The log as a figure draws a run (every channel of a run's figures, NaN where the log has none),
        named by its file; a SpecError naming `kind` when the log has none of that figure's channels."""
        from wmrlab.reports.figures.compare import CHANNELS, MACHINE_CHANNELS
        from wmrlab.reports.figures.loading import series_figure_run
        from wmrlab.reports.timeseries import DERIVED, ChannelSeries

        have = self.series.channels
        drawable = [k for k, needed in FIGURE_CHANNELS.items() if any(c in have for c in needed)]
        if kind not in drawable:
            raise SpecError("kind", kind, f"{self.source} has {', '.join(self.channels)}: a figure of it is "
                                          f"one of {', '.join(drawable) or 'none'}")
        names = ["t", *(c for c in CHANNELS if c not in DERIVED),
                 *(c for c in MACHINE_CHANNELS if c in self.series.channels)]
        blank = np.full(self.series.t.size, np.nan)
        columns = [self.series.channels.get(c, blank) if c != "t" else self.series.t for c in names]
        series = ChannelSeries(tuple(names), np.column_stack(columns), {"name": self.source})
        return series_figure_run(number, self.source, series, {})

    def __repr__(self) -> str:
        return (f"Log({self.source}, {self.series.duration:.3g} s at {self.series.rate:.4g} Hz, "
                f"{', '.join(self.channels)})")


def _wheels(wheels: str | Sequence[str]) -> tuple:
    if isinstance(wheels, str):
        return tuple(w.strip() for w in wheels.split(","))
    if not isinstance(wheels, Sequence):
        raise SpecError("wheels", wheels, "allowed: the right and the left wheel joint's names")
    return tuple(wheels)


def log(path: str | os.PathLike[str], *, joint_states: str = "/joint_states", odom: str = "/odom",
        cmd_vel: str = "/cmd_vel", wheels: str | Sequence[str] = WHEELS,
        motor_states: str = "/dynamic_joint_states", rate: float | None = None) -> Log:
    """Read a robot's own log onto one time base, its channels named as a run's.

    Parameters
    ----------
    path : str or PathLike
        A rosbag1 ``.bag``, a rosbag2 directory (or its ``.db3`` / ``.mcap`` file), or a ``.csv`` with a ``t``
        column [s] and named channels (``x``, ``y``, ``theta``, ``v``, ``omega``, ``v_c``, ``omega_c``,
        ``phi_dot_r``, ``tau_r``, ``i_r``, ``u_r``, …). Bags need the ``logs`` extra.
    joint_states, odom, cmd_vel, motor_states : str
        The topics of the wheel joints (`sensor_msgs/msg/JointState`), the odometry, the velocity commands
        and ros2_control's motor states (current and voltage).
    wheels : str or Sequence[str]
        The right and the left wheel joint's names (or both, comma-separated); TurtleBot3's by default.
    rate : float, optional
        The time base's rate [Hz]; default the fastest topic's median rate.

    Returns
    -------
    Log
        ``.to_pandas()``, ``.summary``, ``.identify()``, ``.replay()``; `plot` draws it beside runs.

    Raises
    ------
    SpecError
        Naming the field: a path that is not there, a topic or joint name, a CSV column or cell, the rate.

    Examples
    --------
    >>> import wmrlab
    >>> run = wmrlab.simulate("thesis/linear-origin-bsc")
    >>> run.to_pandas()[["x", "y", "theta", "v", "omega", "v_c", "omega_c"]].iloc[::10].to_csv("run.csv")
    >>> robot = wmrlab.log("run.csv")
    >>> robot.to_pandas().attrs["units"]["omega"], round(robot.summary["rate"])
    ('rad/s', 100)
    >>> figure = wmrlab.plot([run, robot], "velocities")
    """
    from wmrlab.logs import LogTopics, read_log

    if not isinstance(path, (str, os.PathLike)):
        raise SpecError("path", type(path).__name__, "a path to a log file or a rosbag2 directory")
    if not Path(path).exists():
        raise SpecError("path", os.fspath(path), "a log file or a rosbag2 directory that exists")
    topics = LogTopics(joint_states, odom, cmd_vel, _wheels(wheels), motor_states)
    return Log(read_log(path, topics, rate), topics, Path(path))
