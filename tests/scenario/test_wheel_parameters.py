"""`wheel_inertia`, `wheel_friction` and `friction_smoothing` in the `[robot]` and `[plant]` tables: absent or
0, a scenario is normalised, hashed and simulated exactly as before they existed; bad values are refused by
field; the TurtleBot3 Burger preset takes them from ROBOTIS' simulation model."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from wmrlab.scenario import ScenarioSpec, SpecValidationError
from wmrlab.scenario import robots

THESIS = {"controller": "bsc_npid", "duration": 2.0, "trajectory": {"type": "eight"}}
ZEROS = {"wheel_inertia": 0.0, "wheel_friction": [0.0, 0.0], "friction_smoothing": 0.01}


def test_wheels_absent_or_zero_normalise_hash_and_simulate_identically():
    absent = ScenarioSpec.parse(THESIS)
    explicit = ScenarioSpec.parse(dict(THESIS, robot=ZEROS, plant={"mass": 130.0, **ZEROS}))
    plant_only = ScenarioSpec.parse(dict(THESIS, plant={"mass": 130.0}))
    assert absent.normalised() == ScenarioSpec.parse(dict(THESIS, robot=ZEROS)).normalised()
    assert explicit.normalised() == plant_only.normalised()
    assert explicit.content_hash() == plant_only.content_hash()
    assert not {"wheel_inertia", "wheel_friction", "friction_smoothing"} & set(absent.normalised()["robot"])
    from wmrlab.core.simulate import simulate

    a, b = simulate(plant_only.to_setup()), simulate(explicit.to_setup())
    assert a.series.tobytes() == b.series.tobytes() and a.metrics.as_dict() == b.metrics.as_dict()


def test_nonzero_wheels_reach_the_model_and_change_the_hash():
    spec = ScenarioSpec.parse(dict(THESIS, robot={"wheel_inertia": 0.5, "wheel_friction": [1.0, 0.2]},
                                   plant={"wheel_friction": [2.0, 0.0], "friction_smoothing": 0.05}))
    setup = spec.to_setup()
    assert (setup.robot.wheel_inertia, setup.robot.wheel_friction, setup.robot.friction_smoothing) == (
        0.5, (1.0, 0.2), 0.01)
    assert (setup.plant.wheel_inertia, setup.plant.wheel_friction, setup.plant.friction_smoothing) == (
        0.5, (2.0, 0.0), 0.05)
    assert spec.normalised()["robot"]["wheel_friction"] == [1.0, 0.2]
    assert spec.content_hash() != ScenarioSpec.parse(THESIS).content_hash()
    # a stored scenario's normalised form parses back to the same scenario
    again = ScenarioSpec.parse(json.loads(json.dumps(spec.normalised())))
    assert again.content_hash() == spec.content_hash()


@pytest.mark.parametrize("table, field, value, words", [
    ("robot", "wheel_inertia", -0.1, "greater than or equal to 0"),
    ("robot", "wheel_friction", [-1.0, 0.0], "coulomb"),
    ("robot", "wheel_friction", [0.1, 0.0, 0.0], "2 numbers"),
    ("robot", "wheel_friction", 0.1, "2 numbers"),
    ("robot", "friction_smoothing", 0.0, "greater than 0"),
    ("plant", "wheel_friction", [0.1], "2 numbers"),
    ("plant", "wheel_inertia", "heavy", "number"),
])
def test_bad_wheel_values_are_refused_naming_the_field(table, field, value, words):
    with pytest.raises(SpecValidationError) as info:
        ScenarioSpec.parse(dict(THESIS, **{table: {field: value}}))
    error = info.value.errors[0]
    assert error["field"] == f"{table}.{field}"
    assert words in error["message"].lower()


def test_burger_preset_takes_its_wheels_and_centre_of_mass_from_the_mjcf_model():
    preset = robots.get("turtlebot3_burger")
    p = preset.robot
    assert (p.com_offset, p.wheel_inertia, p.wheel_friction) == (-0.032, 0.01, (0.1, 0.0))
    assert "MJCF" in preset.simulation_model and "viscous" in " ".join(preset.assumed)
    # about 9 kg of equivalent mass per wheel on a 1-kg robot (2 J_w/r² in all)
    assert p.effective_mass - p.mass == pytest.approx(2 * 0.01 / 0.033**2)
    # every other preset says that it has no figures for its wheels
    for other in robots.all():
        if other.robot.wheel_inertia == 0.0 and other.robot.wheel_friction == (0.0, 0.0):
            assert any("wheel_inertia = 0" in a for a in other.assumed), other.name


def test_a_preset_scenario_carries_the_wheels_into_the_simulation():
    spec = ScenarioSpec.parse({"controller": "bsc", "robot": "turtlebot3_burger", "duration": 1.0})
    setup = spec.to_setup()
    assert setup.robot.wheel_inertia == 0.01 and setup.plant_params.wheel_friction == (0.1, 0.0)


def test_robots_command_marks_the_simulation_model_figures():
    from wmrlab.cli.main import app

    runner = CliRunner()
    text = runner.invoke(app, ["robots"]).output
    assert "J_w kg·m²" in text and "from the manufacturer's simulation model: ROBOTIS' MJCF" in text
    listed = {p["name"]: p for p in json.loads(runner.invoke(app, ["robots", "--json"]).output)}
    burger = listed["turtlebot3_burger"]
    assert burger["robot"]["wheel_inertia"] == 0.01 and burger["robot"]["wheel_friction"] == [0.1, 0.0]
    assert "MJCF" in burger["simulation_model"]
