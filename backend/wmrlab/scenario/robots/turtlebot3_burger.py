"""ROBOTIS TurtleBot3 Burger with two Dynamixel XL430-W250-T, at its 11.1 V LiPo battery."""

from wmrlab.core.robot import RobotParams
from wmrlab.scenario.robots.base import RobotPreset, servo_motor, velocity_servo

_VOLTS, _STALL_TORQUE, _STALL_CURRENT, _NO_LOAD_RPM, _GEAR = 11.1, 1.4, 1.3, 57.0, 258.5

PRESET = RobotPreset(
    name="turtlebot3_burger",
    label="TurtleBot3 Burger",
    # e-manual, TurtleBot3 specifications: wheel radius 0.033 m, wheel separation 0.160 m, mass ~1 kg,
    # size 138 × 178 × 192 mm; the inertia of a uniform 138 × 178 mm plate of 1 kg (not published).
    # ROBOTIS' MJCF model: centre of mass 32 mm behind the wheel axle, wheel joints with armature 0.01 kg·m²
    # (the rotor reflected through the 258.5:1 gear) and friction loss 0.1 N·m
    robot=RobotParams(mass=1.0, inertia=1.0 * (0.138**2 + 0.178**2) / 12.0, wheel_radius=0.033, half_track=0.080,
                      com_offset=-0.032, torque_limit=_STALL_TORQUE, wheel_inertia=0.01,
                      wheel_friction=(0.1, 0.0)),
    # Dynamixel XL430-W250-T e-manual at 11.1 V: stall torque 1.4 N·m at 1.3 A, no-load speed 57 rev/min,
    # gear ratio 258.5:1 (k_m, k_b and R_a derived as `servo_motor` says)
    motor=servo_motor(_VOLTS, _STALL_TORQUE, _STALL_CURRENT, _NO_LOAD_RPM, _GEAR),
    # its velocity mode ([actuator] type = "velocity_servo"): the no-load speed and the stall torque
    servo=velocity_servo(_STALL_TORQUE, _NO_LOAD_RPM),
    control_rate=30.0,  # the OpenCR firmware's velocity loop
    encoder_ticks=4096,  # the Dynamixel's 12-bit absolute encoder
    max_speed=0.22,
    source="ROBOTIS e-manual: TurtleBot3 specifications; Dynamixel XL430-W250-T",
    simulation_model="ROBOTIS' MJCF model of the TurtleBot3 Burger: com_offset = -0.032 m, "
                     "wheel_inertia = 0.01 kg·m² (wheel joint armature), "
                     "wheel_friction Coulomb 0.1 N·m (wheel joint friction loss)",
    assumed=("inertia: uniform plate", "wheel_friction viscous = 0", "inductance: L_a/R_a = 1 ms",
             "velocity servo: speed loop time constant 50 ms"),
)
