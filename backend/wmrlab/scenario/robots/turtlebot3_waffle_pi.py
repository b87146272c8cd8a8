"""ROBOTIS TurtleBot3 Waffle Pi with two Dynamixel XM430-W210-T, at its 11.1 V LiPo battery."""

from wmrlab.core.robot import RobotParams
from wmrlab.scenario.robots.base import RobotPreset, servo_motor, velocity_servo

_VOLTS, _STALL_TORQUE, _STALL_CURRENT, _NO_LOAD_RPM, _GEAR = 11.1, 2.7, 2.1, 70.0, 212.6

PRESET = RobotPreset(
    name="turtlebot3_waffle_pi",
    label="TurtleBot3 Waffle Pi",
    # e-manual, TurtleBot3 specifications: wheel radius 0.033 m, wheel separation 0.287 m, mass ~1.8 kg,
    # size 281 × 306 × 141 mm; the inertia of a uniform 281 × 306 mm plate (not published)
    robot=RobotParams(mass=1.8, inertia=1.8 * (0.281**2 + 0.306**2) / 12.0, wheel_radius=0.033, half_track=0.1435,
                      com_offset=0.0, torque_limit=_STALL_TORQUE),
    # Dynamixel XM430-W210-T e-manual at 11.1 V: stall torque 2.7 N·m at 2.1 A, no-load speed 70 rev/min,
    # gear ratio 212.6:1
    motor=servo_motor(_VOLTS, _STALL_TORQUE, _STALL_CURRENT, _NO_LOAD_RPM, _GEAR),
    # its velocity mode ([actuator] type = "velocity_servo"): the no-load speed and the stall torque
    servo=velocity_servo(_STALL_TORQUE, _NO_LOAD_RPM),
    control_rate=30.0,
    encoder_ticks=4096,
    max_speed=0.26,
    source="ROBOTIS e-manual: TurtleBot3 specifications; Dynamixel XM430-W210-T",
    assumed=("inertia: uniform plate", "com_offset = 0", "wheel_inertia = 0, wheel_friction = 0",
             "inductance: L_a/R_a = 1 ms", "velocity servo: speed loop time constant 50 ms"),
)
