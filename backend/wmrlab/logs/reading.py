"""`read_log`: a bag or a CSV into the time series of a run."""

from __future__ import annotations

from pathlib import Path

from wmrlab.errors import UsageError
from wmrlab.logs.bag import is_bag, read_streams
from wmrlab.logs.csv_log import read_csv
from wmrlab.logs.resample import resample
from wmrlab.logs.series import LogSeries
from wmrlab.logs.topics import LogTopics


def read_log(path: str | Path, topics: LogTopics | None = None, rate: float | None = None) -> LogSeries:
    """Read a robot's log onto one time base.

    Parameters
    ----------
    path : str or Path
        A rosbag1 `.bag`, a rosbag2 directory or its `.db3` / `.mcap` file, or a `.csv` with named columns.
    topics : LogTopics, optional
        The topics and wheel joints to read (default: /joint_states, /odom, /cmd_vel, /dynamic_joint_states,
        TurtleBot3's wheels).
    rate : float, optional
        The time base's rate [Hz]; default the fastest topic's median rate.

    Returns
    -------
    LogSeries
        The channels on one time base, gaps and outliers reported and left NaN.

    Raises
    ------
    UsageError
        When the file cannot be read; SpecError (a UsageError) naming the field when a topic, a joint or a
        column is not what wmrlab reads.
    """
    path = Path(path)
    if not path.exists():
        raise UsageError(f"{path}: no such file or directory")
    if path.suffix.lower() == ".csv":
        stream, _ = read_csv(path)
        return resample(path.name, [stream], rate)
    if not is_bag(path):
        raise UsageError(f"{path}: allowed: a rosbag1 .bag, a rosbag2 directory, .db3 or .mcap, or a .csv")
    return resample(path.name, read_streams(path, topics or LogTopics()), rate)
