"""ScenarioSpec: every bad field is named with its value and what is allowed; good files load alike."""

import json
import math

import pytest

from wmrlab.core.gains import NPIDGains, gain_names, thesis_gains
from wmrlab.core.trajectories import Eight, Formula
from wmrlab.paths import experiments_dir
from wmrlab.scenario import ScenarioSpec, SpecValidationError, load_document, load_scenario
from wmrlab.scenario.schema import MAX_STEPS

# (document, field named, a word the message must contain)
INVALID = {
    "unknown field": ({"controller": "bsc", "durration": 5}, "durration", "unknown field"),
    "unknown nested field": ({"controller": "bsc", "trajectory": {"type": "linear", "vz": 1}},
                             "trajectory.vz", "unknown field"),
    "unknown robot field": ({"controller": "bsc", "robot": {"wheels": 3}}, "robot.wheels", "unknown field"),
    "missing controller": ({}, "controller", "required"),
    "unknown controller": ({"controller": "lqr"}, "controller", "bsc_npid"),
    "string for number": ({"controller": "bsc", "duration": "10"}, "duration", "number"),
    "boolean for number": ({"controller": "bsc", "dt": True}, "dt", "number"),
    "negative duration": ({"controller": "bsc", "duration": -1.0}, "duration", "greater than 0"),
    "dt too small": ({"controller": "bsc", "dt": 1e-7}, "dt", "greater than or equal to 0.00001"),
    "dt above duration": ({"controller": "bsc", "duration": 0.01, "dt": 0.1}, "duration",
                          "at least one step"),
    "nan": ({"controller": "bsc", "dt": math.nan}, "dt", "finite"),
    "inf": ({"controller": "bsc", "duration": math.inf}, "duration", "finite"),
    "inf in a gain": ({"controller": "bsc", "gains": {"kx": math.inf}}, "gains.kx", "finite"),
    "unknown gain": ({"controller": "bsc", "gains": {"kp1": 3.0}}, "gains.kp1", "kx, ky, kth, k1, k2"),
    "negative gain": ({"controller": "bsc_pid", "gains": {"ki1": -1.0}}, "gains.ki1", "0 <= gain"),
    "gains not a table": ({"controller": "bsc", "gains": [1, 2]}, "gains", "dictionary"),
    "budget": ({"controller": "bsc", "duration": 3600.0, "dt": 1e-5}, "duration", f"{MAX_STEPS} steps"),
    "short pose": ({"controller": "bsc", "initial_pose": [1.0, 2.0]}, "initial_pose", "3 numbers"),
    "pose out of range": ({"controller": "bsc", "initial_pose": [0, 0, 1e9]}, "initial_pose", "10000"),
    "text in pose": ({"controller": "bsc", "initial_pose": [0, 0, "north"]}, "initial_pose.2", "number"),
    "unknown trajectory": ({"controller": "bsc", "trajectory": {"type": "spiral"}}, "trajectory", "formula"),
    "eight out of range": ({"controller": "bsc", "trajectory": {"type": "eight", "ax": 1e9}}, "trajectory.ax",
                           "1000"),
    "standing circle": ({"controller": "bsc", "trajectory": {"type": "circle", "omega": 0.0}},
                        "trajectory.omega", "must not be 0"),
    "formula import": ({"controller": "bsc",
                        "trajectory": {"type": "formula", "x": "__import__('os')", "y": "t"}},
                       "trajectory.x", "not allowed"),
    "formula attribute": ({"controller": "bsc", "trajectory": {"type": "formula", "x": "t", "y": "t.real"}},
                          "trajectory.y", "not allowed"),
    "formula too long": ({"controller": "bsc",
                          "trajectory": {"type": "formula", "x": "t+" * 150 + "t", "y": "t"}},
                         "trajectory.x", "200"),
    "formula missing y": ({"controller": "bsc", "trajectory": {"type": "formula", "x": "t"}}, "trajectory.y",
                          "required"),
    "formula not finite": ({"controller": "bsc", "trajectory": {"type": "formula", "x": "log(t)", "y": "t"}},
                           "trajectory", "finite"),
    "massless robot": ({"controller": "bsc", "robot": {"mass": 0.0}}, "robot.mass", "greater than 0"),
    "inertia below m d^2": ({"controller": "bsc", "robot": {"inertia": 1.0}}, "robot.inertia", "I − m_t d²"),
    "plant inertia": ({"controller": "bsc", "plant": {"inertia": 1.0}}, "plant.inertia", "I − m_t d²"),
    "torque limit": ({"controller": "bsc", "robot": {"torque_limit": -5.0}}, "robot.torque_limit",
                     "greater than 0"),
    "dynamics": ({"controller": "bsc", "dynamics": "simulink"}, "dynamics", "'appendix' or 'text'"),
    "disturbance type": ({"controller": "bsc", "disturbance": {"amplitude": "4"}}, "disturbance.amplitude",
                         "number"),
    "name type": ({"controller": "bsc", "name": 3}, "name", "string"),
}


@pytest.mark.parametrize("case", INVALID.values(), ids=INVALID.keys())
def test_invalid_documents_name_field_value_and_allowed(case):
    document, field, allowed = case
    with pytest.raises(SpecValidationError) as info:
        ScenarioSpec.parse(document)
    errors = info.value.errors
    named = [e for e in errors if e["field"] == field]
    assert named, errors
    assert allowed in named[0]["message"], named[0]
    if "required" not in allowed:
        assert "value" in named[0]
    assert str(info.value).startswith(field)


def test_every_bad_field_is_reported_at_once():
    with pytest.raises(SpecValidationError) as info:
        ScenarioSpec.parse({"controller": "bsc", "duration": -1.0, "dt": "x", "colour": "red"})
    assert {e["field"] for e in info.value.errors} == {"duration", "dt", "colour"}


def test_prefix_names_the_enclosing_document():
    with pytest.raises(SpecValidationError) as info:
        ScenarioSpec.parse({"controller": "bsc", "gains": {"kz": 1.0}}, prefix="scenario")
    assert info.value.errors[0]["field"] == "scenario.gains.kz"


def test_defaults_and_gains_fill_in():
    spec = ScenarioSpec.parse({"controller": "bsc_npid", "gains": {"kx": 30}})
    assert spec.full_gains() == {**{n: getattr(thesis_gains("bsc_npid"), n) for n in gain_names("bsc_npid")},
                                 "kx": 30.0}
    setup = spec.to_setup()
    assert setup.gains == NPIDGains(kx=30.0) and setup.duration == 10.0 and setup.dt == 0.001
    assert setup.plant is None and setup.robot.torque_limit is None


def test_integers_are_numbers_and_lists_are_vectors():
    spec = ScenarioSpec.parse({"controller": "bsc", "duration": 5, "initial_pose": [1, 2, 0]})
    assert spec.duration == 5.0 and spec.initial_pose == (1.0, 2.0, 0.0)


def test_plant_overrides_only_what_it_names():
    setup = ScenarioSpec.parse({"controller": "bsc", "robot": {"mass": 100.0},
                                "plant": {"inertia": 20.0, "torque_limit": 50.0}}).to_setup()
    assert setup.robot.mass == setup.plant.mass == 100.0
    assert setup.plant.inertia == 20.0 and setup.robot.inertia == 15.0656
    assert setup.plant_params.torque_limit == 50.0


def test_normalised_round_trips_and_hash_ignores_the_name():
    spec = ScenarioSpec.parse({"controller": "bsc", "name": "a", "trajectory": {"type": "eight"}})
    again = ScenarioSpec.parse(json.loads(json.dumps(spec.normalised())))
    assert again.normalised() == spec.normalised()
    assert again.to_setup() == spec.to_setup()
    assert again.content_hash() == spec.content_hash()
    renamed = ScenarioSpec.parse({**spec.normalised(), "name": "b"})
    assert renamed.content_hash() == spec.content_hash()
    changed = ScenarioSpec.parse({**spec.normalised(), "duration": 11.0})
    assert changed.content_hash() != spec.content_hash()


TOML = """
controller = "bsc_pid"
name = "formula run"
duration = 12.5
initial_pose = [0.5, -1.0, 1.5707963267948966]
initial_velocity = [0.2, 0.0]
dynamics = "text"

[gains]
kx = 12.0
kd2 = 0.5

[trajectory]
type = "formula"
x = "3*sin(t/4)"
y = "t**2/10 + exp(-t)"

[disturbance]
amplitude = 4.0
frequency = 2.0

[robot]
torque_limit = 100.0

[plant]
mass = 132.0
"""


def test_toml_and_json_files_load_the_same_scenario(tmp_path):
    (tmp_path / "s.toml").write_text(TOML)
    toml_spec = load_scenario(tmp_path / "s.toml")
    (tmp_path / "s.json").write_text(json.dumps(load_document(tmp_path / "s.toml")))
    json_spec = load_scenario(tmp_path / "s.json")
    assert toml_spec == json_spec
    assert toml_spec.content_hash() == json_spec.content_hash()
    setup = toml_spec.to_setup()
    assert setup.trajectory == Formula("3*sin(t/4)", "t**2/10 + exp(-t)")
    assert setup.plant.mass == 132.0 and setup.plant.torque_limit == 100.0 and setup.gains.kd2 == 0.5


@pytest.mark.parametrize("text, suffix, message", [
    ("controller = ", ".toml", "not valid TOML"),
    ("{\"controller\": ", ".json", "not valid JSON"),
    ("[1, 2]", ".json", "expected an object"),
    ("controller: bsc", ".yaml", "unknown file type"),
])
def test_unreadable_files_are_wmrlab_errors(tmp_path, text, suffix, message):
    from wmrlab.errors import WmrlabError

    path = tmp_path / f"s{suffix}"
    path.write_text(text)
    with pytest.raises(WmrlabError, match=message):
        load_scenario(path)
    with pytest.raises(WmrlabError, match="no such file"):
        load_scenario(tmp_path / "missing.toml")


THESIS = sorted(p for p in (experiments_dir() / "thesis").glob("*.toml") if p.name != "tables.toml")


def test_the_thesis_directory_holds_its_thirteen_scenarios():
    assert len(THESIS) == 13


@pytest.mark.parametrize("path", THESIS, ids=lambda p: p.name)
def test_every_thesis_scenario_parses(path):
    spec = load_scenario(path)
    thesis = thesis_gains(spec.controller)
    assert spec.full_gains() == {n: getattr(thesis, n) for n in gain_names(spec.controller)}
    assert spec.dt == 0.001
    if spec.trajectory.type == "eight":
        assert spec.to_setup().trajectory == Eight()
        assert spec.duration == pytest.approx(20 * math.pi)
    else:
        assert spec.duration == 10.0


def test_the_tables_file_names_existing_scenarios():
    tables = load_document(experiments_dir() / "thesis" / "tables.toml")
    names = {p.name for p in THESIS}
    assert {row["scenario"] for row in tables["row"]} <= names
    assert all(len(row["thesis"]) == 4 for row in tables["row"])
