"""GET /api/defaults: what a scenario's and a tuning spec's left-out fields are, as the dashboard's forms show
them: each value is the one the spec models give a spec that leaves the field out."""

from __future__ import annotations

from wmrlab.core.robot import RobotParams
from wmrlab.scenario import ScenarioSpec
from wmrlab.tuning import TuningSpec


def test_each_scenario_default_is_what_a_scenario_without_the_field_gets(queue_only):
    defaults = queue_only.get("/api/defaults").json()["scenario"]
    bare = ScenarioSpec.parse({"controller": "bsc"})
    assert {k: v for k, v in bare.model_dump(mode="json").items() if k not in ("controller", "robot")} == \
        {k: v for k, v in defaults.items() if k != "robot"}
    # the whole robot table, wheel figures too: Table 3.1's robot as the core builds it
    robot = RobotParams(**{**defaults["robot"], "wheel_friction": tuple(defaults["robot"]["wheel_friction"])})
    assert robot == bare.robot.build() == RobotParams()
    assert defaults["duration"] == 10.0 and defaults["robot"]["torque_limit"] is None  # no saturation


def test_each_tuning_default_is_what_a_tuning_spec_without_the_setting_gets(queue_only):
    defaults = queue_only.get("/api/defaults").json()["tuning"]
    bare = TuningSpec.parse({"controller": "bsc", "scenario": {"controller": "bsc"}})
    assert bare.model_dump(mode="json", include=set(defaults)) == defaults
    assert (defaults["population"], defaults["generations"]) == (30, 30)  # Table 4.1
