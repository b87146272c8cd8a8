"""The options that say where in a log wmrlab finds the wheels, the odometry, the commands and the motors
(`wmrlab log inspect`, `wmrlab identify`, `wmrlab replay`)."""

from __future__ import annotations

import typer

LOG = typer.Argument(..., metavar="LOG", exists=True,
                     help="A rosbag1 .bag, a rosbag2 directory (or its .db3 / .mcap file), or a .csv with a "
                          "`t` column and named channels.")
JOINT_STATES = typer.Option("/joint_states", "--joint-states", help="The sensor_msgs/msg/JointState topic.")
ODOM = typer.Option("/odom", "--odom", help="The nav_msgs/msg/Odometry topic.")
CMD_VEL = typer.Option("/cmd_vel", "--cmd-vel",
                       help="The geometry_msgs/msg/Twist topic of velocity commands.")
MOTOR_STATES = typer.Option("/dynamic_joint_states", "--motor-states",
                            help="The control_msgs/msg/DynamicJointState topic (ros2_control's) whose wheel "
                                 "joints' `current` and `voltage` interfaces are the motors'.")
WHEELS = typer.Option("wheel_right_joint,wheel_left_joint", "--wheels",
                      help="The right and the left wheel joint's names in the joint states, comma-separated.")


def log_topics(joint_states: str, odom: str, cmd_vel: str, wheels: str,
               motor_states: str = "/dynamic_joint_states"):
    """The LogTopics of the options (a SpecError names the option that is wrong)."""
    from wmrlab.logs import LogTopics

    return LogTopics(joint_states, odom, cmd_vel, tuple(w.strip() for w in wheels.split(",")), motor_states)
