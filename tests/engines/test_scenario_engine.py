"""`[plant] engine = "mujoco"` and its fields in a scenario: validated by name, hashed only when set, a model
file read relative to the scenario file by the command line and never named through the API's documents."""

from __future__ import annotations

import pytest

from wmrlab.core.engines.mjcf import generated_model
from wmrlab.core.robot import RobotParams
from wmrlab.errors import SpecError
from wmrlab.scenario.errors import SpecValidationError
from wmrlab.scenario.loading import load_scenario
from wmrlab.scenario.schema import ScenarioSpec

BASE = {"controller": "bsc", "robot": "turtlebot3_burger", "duration": 1.0, "dt": 0.001}


def test_a_plant_without_engine_fields_normalises_as_before_they_existed():
    spec = ScenarioSpec.parse({**BASE, "plant": {"mass": 1.2}})
    engine_fields = {"engine", "model", "base", "wheels", "timestep", "friction"}
    assert set(spec.normalised()["plant"]).isdisjoint(engine_fields)
    assert spec.to_setup().engine is None


def test_the_engine_fields_reach_the_setup_and_the_hash():
    plain = ScenarioSpec.parse(BASE)
    mujoco = ScenarioSpec.parse({**BASE, "plant": {"engine": "mujoco", "friction": 0.5, "timestep": 0.0005}})
    other = ScenarioSpec.parse({**BASE, "plant": {"engine": "mujoco", "friction": 0.4, "timestep": 0.0005}})
    assert len({plain.content_hash(), mujoco.content_hash(), other.content_hash()}) == 3
    engine = mujoco.to_setup().engine
    assert (engine.name, engine.friction, engine.timestep) == ("mujoco", 0.5, 0.0005)
    assert engine.steps_per_sample(0.001) == 2
    assert mujoco.with_controller("bsc_pid").to_setup().engine == engine
    assert ScenarioSpec.parse(mujoco.normalised()).content_hash() == mujoco.content_hash()


@pytest.mark.parametrize("plant, field", [
    ({"friction": 0.5}, "plant.friction"),  # a MuJoCo field without the engine
    ({"engine": "bullet"}, "plant.engine"),
    ({"engine": "mujoco", "timestep": 0.0003}, "plant.timestep"),  # does not divide dt
    ({"engine": "mujoco", "wheels": ["a", "a"]}, "plant.wheels"),
    ({"engine": "mujoco", "model": "robot.xml"}, "plant.model"),  # a path: the command line's only
    ({"engine": "mujoco", "model": '<mujoco><asset><texture file="/etc/passwd"/></asset></mujoco>'},
     "plant.model"),
])
def test_bad_engine_fields_are_named(plant, field):
    with pytest.raises(SpecValidationError) as caught:
        ScenarioSpec.parse({**BASE, "plant": plant})
    assert field in str(caught.value)


def test_a_model_file_is_read_relative_to_the_scenario_file(tmp_path):
    (tmp_path / "models").mkdir()
    text = generated_model(RobotParams(mass=1.0, inertia=0.0042, wheel_radius=0.033, half_track=0.08,
                                       com_offset=0.0), name="from_file")
    (tmp_path / "models" / "robot.xml").write_text(text, encoding="utf-8")
    scenario = 'controller = "bsc"\n[plant]\nengine = "mujoco"\nmodel = "{}"\n'
    (tmp_path / "run.toml").write_text(scenario.format("models/robot.xml"), encoding="utf-8")
    assert load_scenario(tmp_path / "run.toml").to_setup().engine.model == text
    (tmp_path / "missing.toml").write_text(scenario.format("none.xml"), encoding="utf-8")
    with pytest.raises(SpecError) as caught:
        load_scenario(tmp_path / "missing.toml")
    assert caught.value.field == "plant.model"
