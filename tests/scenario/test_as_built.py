"""`as_built = true` beside `robot = "name"`: the preset's motors, controller rate and encoders, each
overridable."""

import pytest

from wmrlab.scenario import robots
from wmrlab.scenario.errors import SpecValidationError
from wmrlab.scenario.schema import ScenarioSpec


def _spec(**fields) -> ScenarioSpec:
    return ScenarioSpec.parse({"controller": "bsc_npid", **fields})


def test_as_built_adds_the_presets_motors_rate_and_encoders_to_its_body():
    preset = robots.get("turtlebot3_burger")
    spec = _spec(robot="turtlebot3_burger", as_built=True)
    assert spec.robot.build() == preset.robot
    assert spec.actuator.build() == preset.motor
    assert spec.control.rate == preset.control_rate and spec.control.delay == 0
    assert spec.sensors.encoder_ticks == preset.encoder_ticks and spec.sensors.pose_noise is None
    assert spec.realism_fields()["as_built"] is True


def test_the_body_alone_adds_no_layer():
    spec = _spec(robot="turtlebot3_burger")
    assert spec.actuator.type == "ideal" and spec.control.rate is None and spec.sensors.encoder_ticks is None


def test_a_preset_without_a_rate_adds_its_motors_only():
    spec = _spec(robot="thesis", as_built=True)
    assert spec.actuator.build() == robots.get("thesis").motor
    assert spec.control.rate is None and spec.sensors.encoder_ticks is None


@pytest.mark.parametrize("table, field, value", [
    ({"control": {"rate": 50.0}}, "control.rate", 50.0),
    ({"control": {"delay": 2}}, "control.delay", 2),
    ({"sensors": {"encoder_ticks": 1024}}, "sensors.encoder_ticks", 1024),
    ({"actuator": {"voltage_limit": 6.0}}, "actuator.voltage_limit", 6.0),
    ({"actuator": {"type": "ideal"}}, "actuator.type", "ideal"),
])
def test_every_table_the_scenario_writes_wins_field_by_field(table, field, value):
    preset = robots.get("turtlebot3_burger")
    spec = _spec(robot="turtlebot3_burger", as_built=True, **table)
    part, name = field.split(".")
    assert getattr(getattr(spec, part), name) == value
    # the fields it does not write stay the preset's
    assert spec.sensors.encoder_ticks == (1024 if "sensors" in table else preset.encoder_ticks)
    assert spec.control.rate == (50.0 if "rate" in table.get("control", {}) else preset.control_rate)
    assert spec.actuator.gear_ratio == preset.motor.gear_ratio


def test_an_as_built_scenario_survives_its_own_dump_and_its_normal_form():
    spec = _spec(robot="turtlebot3_waffle_pi", as_built=True)
    assert ScenarioSpec.parse(spec.model_dump()).normalised() == spec.normalised()
    again = ScenarioSpec.parse(spec.normalised())
    assert again.normalised() == spec.normalised() and again.content_hash() == spec.content_hash()


@pytest.mark.parametrize("fields, words", [
    ({"as_built": True}, "needs a robot preset beside it"),
    ({"as_built": True, "robot": {"mass": 10.0}}, "needs a robot preset beside it"),
    ({"as_built": "yes", "robot": "thesis"}, "valid boolean"),
])
def test_as_built_without_a_preset_is_refused_by_name(fields, words):
    with pytest.raises(SpecValidationError) as caught:
        _spec(**fields)
    error = caught.value.errors[0]
    assert error["field"] == "as_built" and words in error["message"]
