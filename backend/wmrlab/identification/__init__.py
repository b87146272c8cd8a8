"""Identifying a torque-driven robot's parameters from its own log (`wmrlab.logs`), and replaying a log
through a robot's model.

    from wmrlab.logs import read_log
    from wmrlab.identification import identify
    result = identify(read_log("run.mcap"), base_robot, "turtlebot3_burger")
    result.estimate("effective_mass").value, result.heldout

The package sits beside the tuning on the core (it uses the core's robot and nothing above it).
"""

from wmrlab.identification.command_replay import command_replay, replay_log
from wmrlab.identification.estimates import CONFIDENCE, PARAMETERS, Estimate
from wmrlab.identification.identification import Identification, identify
from wmrlab.identification.motion import motion
from wmrlab.identification.preset_file import preset_text, servo_text
from wmrlab.identification.servo import ServoEstimate, identify_servo
from wmrlab.identification.replay import Replay, replay
from wmrlab.identification.velocity_drive import VelocityDrive, identify_velocity_drive

__all__ = ["CONFIDENCE", "PARAMETERS", "Estimate", "Identification", "Replay", "ServoEstimate", "VelocityDrive",
           "command_replay", "identify", "identify_servo", "identify_velocity_drive", "motion", "preset_text",
           "replay", "replay_log", "servo_text"]
