"""The thesis's robot: Table 3.1 (Fufa 2022), body and motors."""

from wmrlab.core.motor import THESIS_GEAR_RATIO, Actuator
from wmrlab.core.robot import RobotParams
from wmrlab.scenario.robots.base import RobotPreset

PRESET = RobotPreset(
    name="thesis",
    label="Thesis robot (Table 3.1)",
    # Table 3.1: m_t = 120 kg, I = 15.0656 kg·m², r = 0.135 m, L = 0.33 m, d = 0.10 m, τ_max = 20.45 N·m
    robot=RobotParams(mass=120.0, inertia=15.0656, wheel_radius=0.135, half_track=0.33, com_offset=0.10,
                      torque_limit=20.45),
    # Table 3.1: R_a = 6 Ω, L_a = 0.01 H, k_m = 0.2247 N·m/A, k_b = 0.02 V·s/rad, V_max = 24 V, I_max = 4 A
    motor=Actuator("dc_motor", resistance=6.0, inductance=0.01, torque_constant=0.2247, back_emf_constant=0.02,
                   gear_ratio=THESIS_GEAR_RATIO, voltage_limit=24.0, current_limit=4.0),
    control_rate=None,  # the thesis simulates continuous control
    encoder_ticks=None,
    max_speed=None,
    source="Fufa 2022, Table 3.1",
    assumed=("gear_ratio = τ_max/(k_m I_max) ≈ 22.75 (not given)",
             "wheel_inertia = 0, wheel_friction = 0 (the thesis's model has neither)"),
    note="k_b = 0.02 V·s/rad is printed beside k_m = 0.2247 N·m/A; in SI units they should be equal. The printed "
         "values are kept.",
)
