"""rosbag1 and rosbag2 (SQLite or MCAP) logs through `rosbags`: every topic's figures, and the streams of the
topics wmrlab reads (`LogTopics`)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from wmrlab.errors import SpecError, UsageError
from wmrlab.logs.stream import Stream
from wmrlab.logs.topics import (DYNAMIC_JOINT_STATE, JOINT_STATE, MOTOR_INTERFACES, ODOMETRY, ROLE_CHANNELS,
                                TWIST, TWIST_STAMPED, LogTopics)

READ_TYPES = {"joint_states": (JOINT_STATE,), "odom": (ODOMETRY,), "cmd_vel": (TWIST, TWIST_STAMPED),
              "motor_states": (DYNAMIC_JOINT_STATE,)}


def _any_reader():
    try:
        from rosbags.highlevel import AnyReader
    except ImportError:
        raise UsageError("reading a bag needs rosbags: pip install 'wmrlab[logs]'") from None
    return AnyReader


def is_bag(path: Path) -> bool:
    """A rosbag1 file (`.bag`), a rosbag2 directory (with metadata.yaml) or storage file (.db3, .mcap)."""
    return path.suffix in (".bag", ".db3", ".mcap") or (path.is_dir() and (path / "metadata.yaml").is_file())


def _open(path: Path):
    AnyReader = _any_reader()
    from rosbags.typesys import Stores, get_typestore

    reader = AnyReader([path], default_typestore=get_typestore(Stores.ROS2_HUMBLE))
    try:
        reader.open()
    except Exception as exc:  # rosbags' own errors: not a bag, an unknown storage, a damaged file
        raise UsageError(f"{path}: not a readable rosbag1 or rosbag2 log ({exc})") from None
    return reader


def _damaged(path: Path, exc: Exception) -> UsageError:
    return UsageError(f"{path}: a damaged or unreadable log ({type(exc).__name__}: {exc})")


def topic_figures(path: Path) -> tuple[list[tuple[str, str, np.ndarray]], float]:
    """(topic, message type, log times [s] from the bag's start) of every topic, and the bag's start [s]."""
    try:
        return _topic_figures(path)
    except UsageError:
        raise
    except Exception as exc:  # rosbags' own errors on a file that opened but does not read through
        raise _damaged(path, exc) from None


def _topic_figures(path: Path):
    reader = _open(path)
    try:
        start = reader.start_time * 1e-9
        times: dict[str, list[float]] = {c.topic: [] for c in reader.connections}
        types = {c.topic: c.msgtype for c in reader.connections}
        for connection, stamp, _ in reader.messages():
            times[connection.topic].append(stamp * 1e-9 - start)
    finally:
        reader.close()
    return [(topic, types[topic], np.asarray(times[topic])) for topic in sorted(times)], start


def read_streams(path: Path, topics: LogTopics) -> list[Stream]:
    """The streams of the topics wmrlab reads that the bag has (a topic of the wrong type is an error)."""
    try:
        return _read_streams(path, topics)
    except UsageError:
        raise
    except Exception as exc:  # rosbags' own errors on a file that opened but does not read through
        raise _damaged(path, exc) from None


def _read_streams(path: Path, topics: LogTopics) -> list[Stream]:
    reader = _open(path)
    try:
        start = reader.start_time * 1e-9
        wanted = {}
        for connection in reader.connections:
            role = topics.role(connection.topic)
            if role is None:
                continue
            if connection.msgtype not in READ_TYPES[role]:
                raise SpecError(role, connection.topic, f"is a {connection.msgtype}; allowed: a topic of "
                                                        f"{' or '.join(READ_TYPES[role])}")
            wanted[connection.id] = (connection, role)
        rows: dict[str, list] = {c.topic: [] for c, _ in wanted.values()}
        times: dict[str, list] = {c.topic: [] for c, _ in wanted.values()}
        connections = [c for c, _ in wanted.values()]
        for connection, stamp, raw in reader.messages(connections=connections) if connections else ():
            role = wanted[connection.id][1]
            message = reader.deserialize(raw, connection.msgtype)
            rows[connection.topic].append(_ROW[role](message, topics, connection.topic))
            times[connection.topic].append(stamp * 1e-9 - start)
    finally:
        reader.close()
    streams = []
    for connection, role in wanted.values():
        streams.append(_stream(connection.topic, connection.msgtype, times[connection.topic],
                               rows[connection.topic], ROLE_CHANNELS[role]))
    return streams


def _stream(topic, msgtype, times, rows, channels) -> Stream:
    table = np.asarray(rows, dtype=float).reshape(len(rows), len(channels))
    order = np.argsort(np.asarray(times), kind="stable")
    values = {name: table[order, i] for i, name in enumerate(channels)}
    if "theta" in values:
        values["theta"] = _unwrap(values["theta"])
    return Stream(topic, msgtype, np.asarray(times, dtype=float)[order], values)


def _unwrap(angle: np.ndarray) -> np.ndarray:
    finite = np.isfinite(angle)
    out = angle.copy()
    out[finite] = np.unwrap(angle[finite])
    return out


def _wheel_indices(names: list[str], topics: LogTopics, topic: str) -> tuple[int, int]:
    """Where the right and the left wheel joint are in a message's joint names."""
    if any(w not in names for w in topics.wheels):
        raise SpecError("wheels", list(topics.wheels), f"{topic} has the joints {names[:20]}; name the right "
                                                        "and the left wheel's")
    return names.index(topics.wheels[0]), names.index(topics.wheels[1])


def _joint_row(message, topics: LogTopics, topic: str) -> list[float]:
    right, left = _wheel_indices(list(message.name), topics, topic)

    def pick(array, i):
        return float(array[i]) if len(array) > i else math.nan

    return [pick(message.position, right), pick(message.position, left), pick(message.velocity, right),
            pick(message.velocity, left), pick(message.effort, right), pick(message.effort, left)]


def _motor_row(message, topics: LogTopics, topic: str) -> list[float]:
    """The wheel joints' `current` and `voltage` interfaces (NaN where a joint does not have one)."""
    wheels = _wheel_indices(list(message.joint_names), topics, topic)

    def interface(wheel: int, name: str) -> float:
        state = message.interface_values[wheel]
        found = list(state.interface_names)
        return float(state.values[found.index(name)]) if name in found else math.nan

    return [interface(wheel, name) for name in MOTOR_INTERFACES for wheel in wheels]


def _odom_row(message, topics, topic) -> list[float]:
    pose, twist = message.pose.pose, message.twist.twist
    q = pose.orientation
    yaw = math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))
    return [pose.position.x, pose.position.y, yaw, twist.linear.x, twist.angular.z]


def _twist_row(message, topics, topic) -> list[float]:
    twist = getattr(message, "twist", message)  # TwistStamped carries its Twist in `twist`
    return [twist.linear.x, twist.angular.z]


_ROW = {"joint_states": _joint_row, "odom": _odom_row, "cmd_vel": _twist_row, "motor_states": _motor_row}
