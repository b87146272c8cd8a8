"""Clearpath Robotics Husky A200 (24 V, skid steer treated as a differential drive)."""

from wmrlab.core.motor import Actuator
from wmrlab.core.robot import RobotParams
from wmrlab.scenario.robots.base import RobotPreset

_VOLTS, _GEAR, _CURRENT, _RESISTANCE = 24.0, 78.71, 20.0, 0.5
_RADIUS = 0.165
# k_b with the no-load speed at 24 V taken as 1.2 × the published top speed of 1.0 m/s
_K = _VOLTS / (1.2 * 1.0 / _RADIUS) / _GEAR
_TORQUE_LIMIT = _GEAR * _K * _CURRENT

PRESET = RobotPreset(
    name="clearpath_husky",
    label="Clearpath Husky",
    # Husky datasheet: mass 50 kg, wheel diameter 330 mm, track 555 mm, size 990 × 670 mm, top speed 1.0 m/s;
    # the inertia of a uniform 990 × 670 mm plate is assumed
    robot=RobotParams(mass=50.0, inertia=50.0 * (0.990**2 + 0.670**2) / 12.0, wheel_radius=_RADIUS,
                      half_track=0.2775, com_offset=0.0, torque_limit=_TORQUE_LIMIT),
    # datasheet: 24 V battery, quadrature encoders of 78,000 pulses per metre; motor, gear and drive figures are
    # not published (assumed: gear 78.71:1, k_m = k_b, R_a = 0.5 Ω, L_a = 0.5 mH, I_max = 20 A)
    motor=Actuator("dc_motor", resistance=_RESISTANCE, inductance=0.5e-3, torque_constant=_K, back_emf_constant=_K,
                   gear_ratio=_GEAR, voltage_limit=_VOLTS, current_limit=_CURRENT),
    control_rate=50.0,  # assumed: the ROS velocity controller's rate
    encoder_ticks=round(78_000 * 2 * 3.141592653589793 * _RADIUS),  # 78,000 per metre of wheel circumference
    max_speed=1.0,
    source="Clearpath Robotics, Husky A200 datasheet",
    assumed=("inertia: uniform plate", "com_offset = 0", "wheel_inertia = 0, wheel_friction = 0",
             "gear 78.71:1", "k_m = k_b from 1.2 × top speed at 24 V",
             "R_a = 0.5 Ω", "L_a = 0.5 mH", "I_max = 20 A", "control rate 50 Hz"),
    note="A four-wheel skid-steer robot, modelled as a differential drive (no wheel slip).",
)
