"""A scenario's name given to several controllers: each run named for its own controller, never another's."""

from __future__ import annotations

from wmrlab.core import controllers
from wmrlab.jobs.submission import simulation_specs
from wmrlab.scenario import load_document
from wmrlab.paths import experiments_dir


def _label(name: str) -> str:
    return controllers.get(name).label


def test_a_presets_name_is_its_own_controllers_and_the_others_get_theirs():
    preset = load_document(experiments_dir() / "thesis" / "eight-p1_2_90-bsc.toml")
    others = [c for c in controllers.names() if c != preset["controller"]][:2]
    specs = simulation_specs(preset, [preset["controller"], *others])
    assert specs[0].name == preset["name"]
    part = preset["name"].split(", ", 1)[1]
    for spec, controller in zip(specs[1:], others):
        assert spec.name == f"{_label(controller)}, {part}"
        assert _label(preset["controller"]) + "," not in spec.name


def test_a_name_without_a_controller_is_prefixed_per_controller_and_kept_for_a_lone_run():
    chosen = list(controllers.names())[:3]
    scenario = {"name": "gusty afternoon", "duration": 1.0}
    specs = simulation_specs(scenario, chosen)
    assert [s.name for s in specs] == [f"{_label(c)}, gusty afternoon" for c in chosen]
    (lone,) = simulation_specs(scenario, chosen[:1])
    assert lone.name == "gusty afternoon"
    assert [s.name for s in simulation_specs({"duration": 1.0}, chosen)] == [None] * 3


def test_a_long_name_stays_within_the_limit_of_a_scenario_name():
    chosen = list(controllers.names())[:2]
    specs = simulation_specs({"name": "x" * 200, "duration": 1.0}, chosen)
    assert all(len(s.name) == 200 for s in specs)
