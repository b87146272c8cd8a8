"""Adept MobileRobots Pioneer 3-DX (12 V, two geared DC motors with 500-tick encoders)."""

from wmrlab.core.motor import Actuator
from wmrlab.core.robot import RobotParams
from wmrlab.scenario.robots.base import RobotPreset

_VOLTS, _GEAR, _CURRENT = 12.0, 38.3, 4.0
_RADIUS = 0.0975
# k_b from the published top speed taken as the no-load speed at 12 V: 1.2 m/s → 12.3 rad/s at the wheel
_K = _VOLTS / (1.2 / _RADIUS) / _GEAR
_TORQUE_LIMIT = _GEAR * _K * _CURRENT

PRESET = RobotPreset(
    name="pioneer_3dx",
    label="Pioneer 3-DX",
    # Pioneer 3-DX datasheet: mass 9 kg, wheel diameter 195 mm, body 455 × 381 mm, top speed 1.2 m/s; the track
    # 0.33 m and the inertia of a uniform 455 × 381 mm plate are assumed
    robot=RobotParams(mass=9.0, inertia=9.0 * (0.455**2 + 0.381**2) / 12.0, wheel_radius=_RADIUS, half_track=0.165,
                      com_offset=0.0, torque_limit=_TORQUE_LIMIT),
    # datasheet: 12 V battery, gear 38.3:1, encoders of 500 ticks per motor revolution; winding and drive
    # figures are not published (assumed: k_m = k_b, R_a = 1 Ω, L_a = 1 mH, I_max = 4 A)
    motor=Actuator("dc_motor", resistance=1.0, inductance=1e-3, torque_constant=_K, back_emf_constant=_K,
                   gear_ratio=_GEAR, voltage_limit=_VOLTS, current_limit=_CURRENT),
    control_rate=10.0,  # the host's command cycle (server information packets every 100 ms)
    encoder_ticks=int(500 * _GEAR),  # 19,150 per wheel revolution
    max_speed=1.2,
    source="Adept MobileRobots, Pioneer 3-DX datasheet",
    assumed=("half_track 0.165 m", "inertia: uniform plate", "com_offset = 0",
             "wheel_inertia = 0, wheel_friction = 0",
             "k_m = k_b from the top speed at 12 V", "R_a = 1 Ω", "L_a = 1 mH", "I_max = 4 A"),
)
