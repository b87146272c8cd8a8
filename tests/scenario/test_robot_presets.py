"""Robot presets: their figures derived from the published numbers, and the sanity checks on load."""

import math
from dataclasses import replace

import pytest

from wmrlab.core.robot import RobotParams
from wmrlab.scenario import robots
from wmrlab.scenario.robots.base import check
from wmrlab.errors import SpecError


def test_every_preset_is_consistent_and_listed():
    assert robots.names()[0] == "thesis"
    assert set(robots.names()) >= {"turtlebot3_burger", "turtlebot3_waffle_pi", "pioneer_3dx", "clearpath_husky"}
    for preset in robots.all():
        check(preset)
        assert preset.source
        # the stall torque is the torque limit, and the motor's stall current fits the drive
        assert preset.motor.stall_torque == pytest.approx(preset.robot.torque_limit, rel=0.02)


def test_thesis_preset_is_table_3_1_with_its_printed_back_emf_constant():
    p = robots.get("thesis")
    assert (p.robot.mass, p.robot.inertia, p.robot.wheel_radius, p.robot.half_track, p.robot.com_offset) == (
        120.0, 15.0656, 0.135, 0.33, 0.10)
    assert (p.motor.resistance, p.motor.inductance, p.motor.torque_constant, p.motor.back_emf_constant) == (
        6.0, 0.01, 0.2247, 0.02)
    assert p.motor.gear_ratio == pytest.approx(20.45 / (0.2247 * 4.0))
    assert "k_b" in p.note


def test_turtlebot3_burger_motor_reproduces_the_dynamixel_figures():
    """XL430-W250-T at 11.1 V: stall 1.4 N·m at 1.3 A, 57 rev/min without load."""
    p = robots.get("turtlebot3_burger")
    a = p.motor
    assert a.stall_torque == pytest.approx(1.4)
    no_load = a.voltage_limit / (a.back_emf_constant * a.gear_ratio)  # wheel rad/s where u = k_b N_g φ̇
    assert no_load * 60 / (2 * math.pi) == pytest.approx(57.0)
    assert a.voltage_limit / a.resistance == pytest.approx(1.3)
    assert p.control_rate == 30.0 and p.encoder_ticks == 4096 and p.robot.half_track == 0.080


@pytest.mark.parametrize("change, field", [
    (dict(robot=RobotParams(mass=1.0, inertia=0.001, com_offset=0.1, torque_limit=1.4)), "inertia"),
    (dict(robot=RobotParams(mass=1.0, inertia=0.01, com_offset=0.0, torque_limit=3.0)), "torque_limit"),
    (dict(control_rate=-1.0), "control_rate"),
])
def test_inconsistent_presets_are_refused_on_load(change, field):
    base = robots.get("turtlebot3_burger")
    with pytest.raises(SpecError) as caught:
        replace(base, **change)
    assert caught.value.field == f"robots.turtlebot3_burger.{field}"
