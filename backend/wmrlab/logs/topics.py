"""Which topics and joints of a log hold what wmrlab uses, and the channels it reads from them."""

from __future__ import annotations

from dataclasses import dataclass

from wmrlab.errors import SpecError

JOINT_STATE = "sensor_msgs/msg/JointState"
ODOMETRY = "nav_msgs/msg/Odometry"
TWIST = "geometry_msgs/msg/Twist"
TWIST_STAMPED = "geometry_msgs/msg/TwistStamped"
# ros2_control's joint_state_broadcaster publishes every state interface of every joint in it
DYNAMIC_JOINT_STATE = "control_msgs/msg/DynamicJointState"
MOTOR_INTERFACES = ("current", "voltage")  # the wheel joints' interfaces read from it, [A] and [V]

# A log's channels, named as a run's where they mean the same, with their units
CHANNEL_UNITS = {
    "x": "m", "y": "m", "theta": "rad", "v": "m/s", "omega": "rad/s",  # /odom: pose and twist
    "v_c": "m/s", "omega_c": "rad/s",  # /cmd_vel: the commanded velocities
    "phi_r": "rad", "phi_l": "rad", "phi_dot_r": "rad/s", "phi_dot_l": "rad/s",  # /joint_states: the wheels
    "tau_r": "N·m", "tau_l": "N·m",  # /joint_states effort
    "i_r": "A", "i_l": "A", "u_r": "V", "u_l": "V",  # /dynamic_joint_states: the motors' currents, voltages
}
MOTOR_CHANNELS = ("i_r", "i_l", "u_r", "u_l")
LOG_CHANNELS = tuple(CHANNEL_UNITS)
# the channels each role of topic gives
ROLE_CHANNELS = {"joint_states": ("phi_r", "phi_l", "phi_dot_r", "phi_dot_l", "tau_r", "tau_l"),
                 "odom": ("x", "y", "theta", "v", "omega"), "cmd_vel": ("v_c", "omega_c"),
                 "motor_states": MOTOR_CHANNELS}


@dataclass(frozen=True)
class LogTopics:
    """The topics read and the two wheel joints' names in `/joint_states` (right first).

    Attributes
    ----------
    joint_states, odom, cmd_vel : str
        Topic names of the `sensor_msgs/msg/JointState`, `nav_msgs/msg/Odometry` and `geometry_msgs/msg/Twist`
        (or `TwistStamped`) messages.
    wheels : tuple of str
        The right and the left wheel joint's names (TurtleBot3's by default).
    motor_states : str
        Topic name of the `control_msgs/msg/DynamicJointState` messages (ros2_control's), whose wheel joints'
        `current` [A] and `voltage` [V] interfaces are the motors' (`i_r`, `i_l`, `u_r`, `u_l`).
    """

    joint_states: str = "/joint_states"
    odom: str = "/odom"
    cmd_vel: str = "/cmd_vel"
    wheels: tuple[str, str] = ("wheel_right_joint", "wheel_left_joint")
    motor_states: str = "/dynamic_joint_states"

    def __post_init__(self):
        for name in ("joint_states", "odom", "cmd_vel", "motor_states"):
            value = getattr(self, name)
            if not isinstance(value, str) or not value.startswith("/") or len(value) > 200:
                raise SpecError(name, value, "allowed: a topic name starting with '/'")
        if (not isinstance(self.wheels, tuple) or len(self.wheels) != 2 or self.wheels[0] == self.wheels[1]
                or not all(isinstance(w, str) and 0 < len(w) <= 200 for w in self.wheels)):
            raise SpecError("wheels", self.wheels, "allowed: two different joint names, right then left")

    def role(self, topic: str) -> str | None:
        """`joint_states`, `odom`, `cmd_vel`, `motor_states` or None for a topic wmrlab does not read."""
        return {self.joint_states: "joint_states", self.odom: "odom", self.cmd_vel: "cmd_vel",
                self.motor_states: "motor_states"}.get(topic)
