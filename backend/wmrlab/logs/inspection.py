"""`inspect_log`: a log's topics, types, rates and duration, and which of wmrlab's channels it gives."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from wmrlab.errors import UsageError
from wmrlab.logs.bag import is_bag, read_streams, topic_figures
from wmrlab.logs.csv_log import CSV_TOPIC, read_csv
from wmrlab.logs.resample import resample
from wmrlab.logs.topics import LogTopics

# what the identification needs, in words, by the channels that give it
USES = (({"tau_r", "tau_l", "phi_dot_r", "phi_dot_l"},
         "wheel torques and speeds: identify a torque-driven robot"),
        ({"tau_r", "tau_l", "v", "omega"},
         "wheel torques and body velocities: identify a torque-driven robot"),
        ({"v", "omega", "x", "y", "theta"}, "pose and velocities: compare with a simulated run (replay)"),
        ({"v_c", "omega_c", "v", "omega"}, "commanded and measured velocities: a velocity-commanded robot"),
        ({"i_r", "i_l", "tau_r", "tau_l"}, "motor currents and wheel torques: the motors' torque per amp"),
        ({"i_r", "i_l", "u_r", "u_l", "phi_dot_r", "phi_dot_l"},
         "motor currents, voltages and wheel speeds: the motors' resistance, inductance and back-EMF"))


@dataclass(frozen=True)
class TopicInfo:
    """One topic: its type, messages, mean rate [Hz] and the span it covers [s] from the log's start."""

    topic: str
    msgtype: str
    count: int
    rate: float | None
    start: float | None
    end: float | None
    read_as: str | None = None  # the role it is read in (joint_states, odom, cmd_vel, motor_states) or None

    def as_dict(self) -> dict:
        return dict(self.__dict__)


@dataclass(frozen=True)
class LogSummary:
    """What `wmrlab log inspect` prints: the topics, the log's duration, its channels on the common time base
    (with the rate), gaps and outliers, and what wmrlab can do with it."""

    source: str
    duration: float
    topics: list[TopicInfo]
    channels: dict[str, str] = field(default_factory=dict)  # channel -> topic
    rate: float | None = None
    gaps: list = field(default_factory=list)
    outliers: list = field(default_factory=list)
    uses: list[str] = field(default_factory=list)
    problem: str | None = None  # why the channels could not be read, if they could not

    def as_dict(self) -> dict:
        return {"source": self.source, "duration": self.duration,
                "topics": [t.as_dict() for t in self.topics],
                "channels": self.channels, "rate": self.rate, "gaps": [g.as_dict() for g in self.gaps],
                "outliers": [o.as_dict() for o in self.outliers], "uses": self.uses, "problem": self.problem}


def _info(topic: str, msgtype: str, times: np.ndarray, role: str | None) -> TopicInfo:
    span = float(times[-1] - times[0]) if times.size > 1 else 0.0
    return TopicInfo(topic, msgtype, int(times.size), (times.size - 1) / span if span > 0 else None,
                     float(times[0]) if times.size else None, float(times[-1]) if times.size else None, role)


def inspect_log(path: str | Path, topics: LogTopics | None = None) -> LogSummary:
    """Summarise a log (see `read_log` for what `path` and `topics` may be)."""
    path, topics = Path(path), topics or LogTopics()
    if not path.exists():
        raise UsageError(f"{path}: no such file or directory")
    if path.suffix.lower() == ".csv":
        stream, _ = read_csv(path)
        infos, streams = [_info(CSV_TOPIC, "csv", stream.t, "csv")], [stream]
    elif is_bag(path):
        figures, _ = topic_figures(path)
        infos = [_info(topic, msgtype, times, topics.role(topic)) for topic, msgtype, times in figures]
        streams = None
    else:
        raise UsageError(f"{path}: allowed: a rosbag1 .bag, a rosbag2 directory, .db3 or .mcap, or a .csv")
    ends = [i.end for i in infos if i.end is not None]
    try:
        series = resample(path.name, streams if streams is not None else read_streams(path, topics))
    except UsageError as exc:
        return LogSummary(path.name, max(ends, default=0.0), infos, problem=str(exc))
    have = set(series.channels)
    uses = [words for needed, words in USES if needed <= have]
    return LogSummary(path.name, max(ends, default=0.0), infos, dict(series.sources), series.rate,
                      series.gaps, series.outliers, uses)
