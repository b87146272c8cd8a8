"""The scenario's [control], [sensors], [actuator] tables and `robot = "name"`: validation and normalisation."""

import pytest

from wmrlab.scenario import schema as scenario_module
from wmrlab.scenario.errors import SpecValidationError
from wmrlab.scenario.schema import ScenarioSpec


def _error(data: dict) -> dict:
    with pytest.raises(SpecValidationError) as caught:
        ScenarioSpec.parse(data)
    return caught.value.errors[0]


@pytest.mark.parametrize("extra, field, words", [
    ({"control": {"rate": 300.0}, "dt": 0.001}, "dt",
     "nearest: 0.00111111 s (3 steps) or 0.000833333 s (4 steps)"),
    ({"control": {}}, "control", "an empty [control] table"),
    ({"control": {"rate": -5.0}}, "control.rate", "greater than 0"),
    ({"control": {"rate": 100.0, "delay": -1}}, "control.delay", "greater than or equal to 0"),
    ({"control": {"rate": 100.0, "delay": 1.5}}, "control.delay", "integer"),
    ({"sensors": {"encoder_ticks": 4096}}, "sensors", "set control.rate"),
    ({"control": {"rate": 100.0}, "sensors": {"encoder_ticks": 0}}, "sensors.encoder_ticks", "greater than or equal to 1"),
    ({"control": {"rate": 100.0}, "sensors": {"pose_noise": [0.1, 0.1]}}, "sensors.pose_noise", "3 numbers"),
    ({"control": {"rate": 100.0}, "sensors": {"pose_noise": [0.1, -0.1, 0.0]}}, "sensors.pose_noise", "[0, 100]"),
    ({"actuator": {"type": "servo"}}, "actuator.type", "'ideal', 'dc_motor' or 'velocity_servo'"),
    ({"actuator": {"type": "dc_motor", "inductance": 1e-4}}, "dt", "dt <= 4.17e-05 s"),
    ({"actuator": {"type": "dc_motor", "resistance": 0.0}}, "actuator.resistance", "greater than 0"),
    ({"actuator": {"type": "dc_motor", "brushes": 2}}, "actuator.brushes", "unknown field"),
    ({"robot": "turtlebot4"}, "robot", "turtlebot3_burger"),
    ({"seed": -1}, "seed", "greater than or equal to 0"),
])
def test_bad_realism_fields_are_named_with_value_and_what_is_allowed(extra, field, words):
    error = _error({"controller": "bsc_npid", **extra})
    assert error["field"] == field
    assert words in error["message"]


def test_a_thesis_scenario_normalises_and_hashes_as_before_the_layers_existed(monkeypatch):
    spec = ScenarioSpec.parse({"controller": "bsc"})
    normalised = spec.normalised()
    assert not {"control", "sensors", "actuator", "seed", "robot_preset"} & set(normalised)
    current = spec.content_hash()
    # the hash of this scenario on main before the realism layers, under that model version (a stored run's
    # dedupe key); a later model version changes it, as it changes the numbers
    monkeypatch.setattr(scenario_module, "MODEL_VERSION", "2")
    assert spec.content_hash() == "3c08d203c6fae1c8f08e51ce628986e1a6e16c360833f70db7525cab4e26c7cb"
    assert current != spec.content_hash()
    assert not spec.to_setup().realistic


def test_layers_reach_the_setup_and_survive_normalisation():
    spec = ScenarioSpec.parse({"controller": "bsc_pid", "control": {"rate": 200.0, "delay": 2},
                               "sensors": {"encoder_ticks": 2048, "pose_noise": [0.01, 0.02, 0.003]},
                               "actuator": {"type": "dc_motor", "current_limit": 3.0}, "seed": 11})
    setup = spec.to_setup()
    assert setup.control.rate == 200.0 and setup.control.delay == 2
    assert setup.sensors.encoder_ticks == 2048 and setup.sensors.pose_noise == (0.01, 0.02, 0.003)
    assert setup.actuator.is_motor and setup.actuator.current_limit == 3.0 and setup.actuator.resistance == 6.0
    assert setup.seed == 11 and setup.realistic
    again = ScenarioSpec.parse(spec.normalised())
    assert again.content_hash() == spec.content_hash() and again.to_setup() == setup
    assert ScenarioSpec.parse({**spec.normalised(), "seed": 12}).content_hash() != spec.content_hash()


def test_a_robot_preset_gives_its_body_and_its_motor_as_the_dc_motor_defaults():
    spec = ScenarioSpec.parse({"controller": "bsc", "robot": "turtlebot3_burger",
                               "actuator": {"type": "dc_motor", "voltage_limit": 12.0}})
    setup = spec.to_setup()
    assert spec.robot_preset == "turtlebot3_burger"
    assert setup.robot.wheel_radius == 0.033 and setup.robot.half_track == 0.080 and setup.robot.mass == 1.0
    assert setup.actuator.gear_ratio == 258.5 and setup.actuator.voltage_limit == 12.0  # the table wins
    assert ScenarioSpec.parse(spec.normalised()).to_setup() == setup
    ideal = ScenarioSpec.parse({"controller": "bsc", "robot": "turtlebot3_burger"}).to_setup()
    assert not ideal.actuator.is_motor and ideal.robot.torque_limit == 1.4
