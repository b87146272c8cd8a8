"""Logs written the way a robot writes them, with rosbags' own writers: a simulated wmrlab run's wheel
joints, odometry and commanded velocities (and with DC motors their currents and voltages, as ros2_control's
/dynamic_joint_states) as real rosbag2 (SQLite, MCAP) and rosbag1 files, or as CSV."""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

STORE = get_typestore(Stores.ROS2_HUMBLE)
WHEELS = ("wheel_right_joint", "wheel_left_joint")
# ros2_control's messages, not in rosbags' own type store: a bag carries their definitions
CONTROL_MSGS = {"control_msgs/msg/InterfaceValue": "string[] interface_names\nfloat64[] values\n",
                "control_msgs/msg/DynamicJointState": "std_msgs/Header header\nstring[] joint_names\n"
                                                      "control_msgs/InterfaceValue[] interface_values\n"}
for _name, _text in CONTROL_MSGS.items():
    STORE.register(get_types_from_msg(_text, _name))


def run_channels(run, every: int = 10, noise: dict[str, float] | None = None, seed: int = 0,
                 drop: tuple[float, float] | None = None) -> dict[str, np.ndarray]:
    """A run's channels as a log holds them, every `every`-th sample: wheel angles and speeds (from v, ω, r,
    L), efforts, pose and twist, commanded velocities, and a DC-motor run's currents i_r, i_l and voltages
    u_r, u_l; Gaussian `noise` (standard deviation by channel) added,
    and the samples with drop[0] <= t < drop[1] left out (a dropped-message gap)."""
    p = run.spec.plant.over(run.spec.robot).build() if run.spec.plant else run.spec.robot.build()
    frame = run.to_pandas()
    t = frame.index.to_numpy()
    v, omega = frame["v"].to_numpy(), frame["omega"].to_numpy()
    speed_r = (v + p.half_track * omega) / p.wheel_radius
    speed_l = (v - p.half_track * omega) / p.wheel_radius
    dt = np.diff(t)
    angle = [np.concatenate([[0.0], np.cumsum(0.5 * (s[1:] + s[:-1]) * dt)]) for s in (speed_r, speed_l)]
    tau_r, tau_l = (_effort(run, frame[name].to_numpy()) for name in ("tau_r", "tau_l"))
    out = {"t": t, "phi_r": angle[0], "phi_l": angle[1], "phi_dot_r": speed_r, "phi_dot_l": speed_l,
           "tau_r": tau_r, "tau_l": tau_l, "x": frame["x"].to_numpy(),
           "y": frame["y"].to_numpy(), "theta": frame["theta"].to_numpy(), "v": v, "omega": omega,
           "v_c": frame["v_c"].to_numpy(), "omega_c": frame["omega_c"].to_numpy()}
    if run.spec.actuator.type == "dc_motor":
        out.update({name: run.channel(name) for name in ("i_r", "i_l", "u_r", "u_l")})
    out = {k: a[::every].copy() for k, a in out.items()}
    rng = np.random.default_rng(seed)
    for name, sigma in (noise or {}).items():
        out[name] += rng.normal(0.0, sigma, out[name].size)
    if drop is not None:
        keep = (out["t"] < drop[0]) | (out["t"] >= drop[1])
        out = {k: a[keep] for k, a in out.items()}
    return out


def _effort(run, tau: np.ndarray) -> np.ndarray:
    """The wheel effort at each sample instant. MuJoCo's plant holds each row's torque over the step after
    it, so the effort at t_k is the mean of the torques held on either side (the row's own torque, written at
    t_k, put a half-step shift into a log of it: the Coulomb friction identified from it came out 5–10 % low);
    wmrlab's own plant records the torque at t_k itself."""
    if run.spec.plant is None or run.spec.plant.engine != "mujoco":
        return tau
    return np.concatenate([tau[:1], 0.5 * (tau[1:] + tau[:-1])])


def _messages(channels: dict[str, np.ndarray]):
    JointState, Odometry, Twist = (STORE.types[n] for n in (
        "sensor_msgs/msg/JointState", "nav_msgs/msg/Odometry", "geometry_msgs/msg/Twist"))
    Header, Time = STORE.types["std_msgs/msg/Header"], STORE.types["builtin_interfaces/msg/Time"]
    g = {n: STORE.types[f"geometry_msgs/msg/{n}"]
         for n in ("Pose", "PoseWithCovariance", "Point", "Quaternion", "Vector3", "TwistWithCovariance")}
    for i, t in enumerate(channels["t"]):
        stamp = Time(sec=int(t), nanosec=int(round((t - int(t)) * 1e9)) % 1_000_000_000)
        ns = int(round(t * 1e9)) + 1_000_000_000  # the bag's clock starts at 1 s
        c = {k: float(a[i]) for k, a in channels.items()}
        # the left wheel first, as a robot may list them
        yield "/joint_states", ns, JointState(
            header=Header(stamp=stamp, frame_id=""), name=[WHEELS[1], WHEELS[0]],
            position=np.array([c["phi_l"], c["phi_r"]]), velocity=np.array([c["phi_dot_l"], c["phi_dot_r"]]),
            effort=np.array([c["tau_l"], c["tau_r"]]))
        half = 0.5 * c["theta"]
        pose = g["Pose"](position=g["Point"](x=c["x"], y=c["y"], z=0.0),
                         orientation=g["Quaternion"](x=0.0, y=0.0, z=math.sin(half), w=math.cos(half)))
        twist = Twist(linear=g["Vector3"](x=c["v"], y=0.0, z=0.0),
                      angular=g["Vector3"](x=0.0, y=0.0, z=c["omega"]))
        yield "/odom", ns, Odometry(header=Header(stamp=stamp, frame_id="odom"), child_frame_id="base_link",
                                    pose=g["PoseWithCovariance"](pose=pose, covariance=np.zeros(36)),
                                    twist=g["TwistWithCovariance"](twist=twist, covariance=np.zeros(36)))
        yield "/cmd_vel", ns, Twist(linear=g["Vector3"](x=c["v_c"], y=0.0, z=0.0),
                                    angular=g["Vector3"](x=0.0, y=0.0, z=c["omega_c"]))
        if "i_r" in c:
            yield MOTOR_TOPIC, ns, _motor_states(Header(stamp=stamp, frame_id=""), c)


def _motor_states(header, c: dict[str, float]):
    """ros2_control's joint states with each wheel's current and voltage interfaces (the left wheel first)."""
    value = STORE.types["control_msgs/msg/InterfaceValue"]
    return STORE.types["control_msgs/msg/DynamicJointState"](
        header=header, joint_names=[WHEELS[1], WHEELS[0]],
        interface_values=[value(interface_names=["velocity", "current", "voltage"],
                                values=np.array([c[f"phi_dot_{j}"], c[f"i_{j}"], c[f"u_{j}"]]))
                          for j in ("l", "r")])


TYPES = {"/joint_states": "sensor_msgs/msg/JointState", "/odom": "nav_msgs/msg/Odometry",
         "/cmd_vel": "geometry_msgs/msg/Twist"}
MOTOR_TOPIC = "/dynamic_joint_states"


def _types(channels: dict[str, np.ndarray]) -> dict[str, str]:
    return {**TYPES, MOTOR_TOPIC: "control_msgs/msg/DynamicJointState"} if "i_r" in channels else TYPES


def write_bag2(path: Path, channels: dict[str, np.ndarray], storage: str = "sqlite3") -> Path:
    """A rosbag2 directory (`sqlite3` or `mcap` storage) of the channels."""
    from rosbags.rosbag2 import StoragePlugin, Writer

    plugin = StoragePlugin.MCAP if storage == "mcap" else StoragePlugin.SQLITE3
    with Writer(path, version=9, storage_plugin=plugin) as writer:
        types = _types(channels)
        connections = {topic: writer.add_connection(topic, msgtype, typestore=STORE)
                       for topic, msgtype in types.items()}
        for topic, ns, message in _messages(channels):
            writer.write(connections[topic], ns, STORE.serialize_cdr(message, types[topic]))
    return path


def write_bag1(path: Path, channels: dict[str, np.ndarray]) -> Path:
    """A ROS 1 bag of the channels (without the motors' topic)."""
    from rosbags.rosbag1 import Writer

    store = get_typestore(Stores.ROS1_NOETIC)
    with Writer(path) as writer:
        connections = {topic: writer.add_connection(topic, msgtype, typestore=store)
                       for topic, msgtype in TYPES.items()}
        for topic, ns, message in (item for item in _messages(channels) if item[0] in TYPES):
            writer.write(connections[topic], ns, STORE.cdr_to_ros1(STORE.serialize_cdr(message, TYPES[topic]),
                                                                   TYPES[topic]))
    return path


def write_csv(path: Path, channels: dict[str, np.ndarray]) -> Path:
    names = list(channels)
    with path.open("w", newline="", encoding="utf-8") as handle:
        writer = csv.writer(handle)
        writer.writerow(names)
        writer.writerows(np.column_stack([channels[n] for n in names]).tolist())
    return path
