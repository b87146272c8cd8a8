"""TuningSpec: defaults from Table 4.1, scenario resolution, normalisation, work budget, field-named errors."""

from __future__ import annotations

import json

import pytest

from wmrlab.core.gains import gain_names
from wmrlab.paths import experiments_dir
from wmrlab.scenario import ScenarioSpec, SpecValidationError
from wmrlab.tuning import TuningSpec
from wmrlab.thesis.tuned import THESIS_RUNS
from wmrlab.tuning.loading import load_tuning_spec
from wmrlab.tuning.spec import MAX_WORK


def errors_of(data, base_dir=None) -> dict[str, dict]:
    with pytest.raises(SpecValidationError) as info:
        TuningSpec.parse(data, base_dir=base_dir)
    return {e["field"]: e for e in info.value.errors}


BASE = {"controller": "bsc_npid", "scenario": {"duration": 1.0}}


def test_defaults_follow_table_4_1():
    spec = TuningSpec.parse(BASE)
    assert (spec.population, spec.generations, spec.objective) == (30, 30, "itae")
    # Table 4.1: UB = [100 1 1 100 1 1 100 100 100] for Kp1 Ki1 Kd1 Kp2 Ki2 Kd2 Kx Ky Kθ, LB = 0
    upper = dict(zip(["kp1", "ki1", "kd1", "kp2", "ki2", "kd2", "kx", "ky", "kth"],
                     [100, 1, 1, 100, 1, 1, 100, 100, 100]))
    assert spec.full_bounds() == {name: (0.0, float(upper[name])) for name in gain_names("bsc_npid")}
    assert TuningSpec.parse({**BASE, "controller": "bsc"}).full_bounds() == {
        name: (0.0, 100.0) for name in ("kx", "ky", "kth", "k1", "k2")}


def test_bounds_override_only_the_given_gains():
    spec = TuningSpec.parse({**BASE, "bounds": {"ki1": [0, 10], "kx": [5, 5]}})
    bounds = spec.full_bounds()
    assert bounds["ki1"] == (0.0, 10.0) and bounds["kx"] == (5.0, 5.0) and bounds["kp1"] == (0.0, 100.0)


def test_scenario_takes_the_tuned_controller():
    spec = TuningSpec.parse({"controller": "bsc", "scenario": {"controller": "bsc_npid", "gains": {"kp1": 3.0},
                                                              "duration": 2.0}})
    (scenario, weight), = spec.scenarios
    assert isinstance(scenario, ScenarioSpec) and scenario.controller == "bsc" and scenario.gains == {}
    assert weight == 1.0 and scenario.duration == 2.0


def test_scenario_paths_are_relative_to_base_dir(tmp_path):
    (tmp_path / "scenarios").mkdir()
    (tmp_path / "scenarios" / "a.toml").write_text('controller = "bsc"\nduration = 2.0\n')
    (tmp_path / "scenarios" / "b.json").write_text(json.dumps({"controller": "bsc", "duration": 3.0}))
    spec = TuningSpec.parse({"controller": "bsc_pid", "scenarios": [
        {"scenario": "scenarios/a.toml", "weight": 2.0}, {"scenario": "scenarios/b.json"}]}, base_dir=tmp_path)
    assert [(s.duration, s.controller, w) for s, w in spec.scenarios] == [(2.0, "bsc_pid", 2.0),
                                                                        (3.0, "bsc_pid", 1.0)]


def test_paths_need_a_base_dir_and_an_existing_file(tmp_path):
    assert "inline" in errors_of({**BASE, "scenario": "a.toml"})["scenario"]["message"]
    assert "no such file" in errors_of({**BASE, "scenario": "missing.toml"}, tmp_path)["scenario"]["message"]


def test_work_counts_every_simulated_step():
    spec = TuningSpec.parse({"controller": "bsc", "population": 4, "generations": 2,
                             "scenarios": [{"scenario": {"duration": 1.0, "dt": 0.01}},
                                           {"scenario": {"duration": 0.5, "dt": 0.001}}]})
    # population × (generations + 1) × Σ (steps + 1 samples)
    assert spec.work() == 4 * 3 * ((100 + 1) + (500 + 1))


def test_work_budget_names_the_field():
    data = {**BASE, "population": 10_000, "generations": 10_000, "scenario": {"duration": 10.0}}
    error = errors_of(data)["generations"]
    assert f"{MAX_WORK:,}" in error["message"]


@pytest.mark.parametrize("patch, field", [
    ({"controller": "pid"}, "controller"),
    ({"objective": "mse"}, "objective"),
    ({"population": 1}, "population"),
    ({"generations": 0}, "generations"),
    ({"parents_mating": 40}, "parents_mating"),
    ({"elitism": 30}, "elitism"),
    ({"bounds": {"k1": [0, 1]}}, "bounds.k1"),
    ({"bounds": {"kx": [5, 1]}}, "bounds.kx"),
    ({"bounds": {"kx": [-1, 1]}}, "bounds.kx"),
    ({"bounds": {"kx": [0, float("inf")]}}, "bounds.kx.1"),
    ({"mutation": {"sigma": 0}}, "mutation.sigma"),
    ({"mutation": {"type": "pygad_random", "shrink": 0.5}}, "mutation.shrink"),
    ({"mutation": {"type": "uniform"}}, "mutation.type"),
    ({"seed": -1}, "seed"),
    ({"stop": {"target": float("nan")}}, "stop.target"),
    ({"stop": {"stall_generations": 0}}, "stop.stall_generations"),
    ({"stop": {"time_budget": 0}}, "stop.time_budget"),
    ({"stop": {"generations": 5}, "generations": 6}, "stop.generations"),
    ({"stop": {"patience": 5}}, "stop.patience"),
    ({"scenario": {"duration": -1}}, "scenario.duration"),
    ({"scenario": {"trajectory": {"type": "eight", "tx": 0}}}, "scenario.trajectory.tx"),
    ({"colour": "red"}, "colour"),
    ({"population": "30"}, "population"),
    ({"seed": True}, "seed"),
    ({"bounds": {"kx": ["0", 1]}}, "bounds.kx.0"),
    ({"bounds": {"kx": [0, 1, 2]}}, "bounds.kx"),
    ({"mutation": {"probability": "0.2"}}, "mutation.probability"),
    ({"scenarios": [{"scenario": {}, "weight": "2"}], "scenario": None}, "scenarios.0.weight"),
])
def test_errors_name_the_field(patch, field):
    errors = errors_of({k: v for k, v in {**BASE, **patch}.items() if v is not None})
    assert field in errors, errors
    assert errors[field]["message"]


def test_scenario_list_errors_name_the_entry():
    errors = errors_of({"controller": "bsc", "scenarios": [{"scenario": {}}, {"scenario": {"dt": 1.0}}]})
    assert "scenarios.1.scenario.dt" in errors
    assert "scenarios.0.weight" in errors_of({"controller": "bsc", "scenarios": [{"scenario": {}, "weight": 0}]})
    assert "scenarios" in errors_of({"controller": "bsc", "scenarios": []})


def test_exactly_one_of_scenario_and_scenarios():
    assert "scenario" in errors_of({"controller": "bsc"})
    assert "scenarios" in errors_of({"controller": "bsc", "scenario": {}, "scenarios": [{"scenario": {}}]})


def test_several_errors_are_reported_together():
    errors = errors_of({"controller": "bsc", "population": 0, "scenario": {"duration": 0}})
    assert {"population", "scenario.duration"} <= set(errors)


def test_stop_generations_sets_the_generation_limit():
    spec = TuningSpec.parse({**BASE, "stop": {"generations": 12}})
    assert spec.total_generations == 12 and spec.work() == 30 * 13 * 1001


def test_normalised_round_trips_and_hash_ignores_names():
    spec = TuningSpec.parse({**BASE, "name": "a", "bounds": {"kx": [1, 2]}, "seed": 3})
    again = TuningSpec.parse(json.loads(json.dumps(spec.normalised())))
    assert again.normalised() == spec.normalised()
    assert again.content_hash() == spec.content_hash()
    renamed = TuningSpec.parse({**BASE, "name": "b", "bounds": {"kx": [1, 2]}, "seed": 3})
    assert renamed.content_hash() == spec.content_hash()
    assert TuningSpec.parse({**BASE, "seed": 4}).content_hash() != TuningSpec.parse({**BASE, "seed": 3}).content_hash()


@pytest.mark.parametrize("controller", THESIS_RUNS)
def test_thesis_runs_use_table_4_1_and_section_5_2(controller):
    spec = load_tuning_spec(experiments_dir() / "tuning" / f"{controller}.toml")
    (scenario, _), = spec.scenarios
    assert spec.controller == controller and (spec.population, spec.total_generations) == (30, 30)
    assert spec.objective == "itae" and spec.full_bounds() == TuningSpec.parse(
        {"controller": controller, "scenario": {}}).full_bounds()
    # Section 5.2: 5 s at a fixed step of 1 ms; eq. 5.1 from [0, 0, 0]
    assert (scenario.duration, scenario.dt, tuple(scenario.initial_pose)) == (5.0, 0.001, (0.0, 0.0, 0.0))
    assert (scenario.trajectory.type, scenario.trajectory.vx, scenario.trajectory.vy) == ("linear", 1.0, 2.0)


def test_every_shipped_tuning_spec_parses():
    paths = sorted((experiments_dir() / "tuning").glob("*.toml"))
    assert len(paths) >= 4
    for path in paths:
        assert load_tuning_spec(path).work() > 0


def _fields(exc) -> dict:
    return {e["field"]: e for e in exc.value.errors}


def test_an_optimizer_is_named_or_given_as_a_table_with_its_settings():
    short = TuningSpec.parse({"controller": "bsc", "optimizer": "de", "scenario": {"duration": 1.0}})
    table = TuningSpec.parse({"controller": "bsc", "optimizer": {"type": "de", "recombination": 0.9},
                              "budget": 300, "scenario": {"duration": 1.0}})
    assert short.optimizer.type == "de" and short.optimizer.recombination == 0.7
    assert table.optimizer.recombination == 0.9 and table.simulation_budget == 300
    assert short.simulation_budget == 30 * 31  # population × (generations + 1) without a budget
    again = TuningSpec.parse(json.loads(json.dumps(table.normalised())))
    assert again.normalised() == table.normalised() and again.content_hash() == table.content_hash()
    assert again.optimizer == table.optimizer and "elitism" not in table.normalised()
    pareto = TuningSpec.parse({"controller": "bsc", "optimizer": {"type": "nsga2", "against": "peak_torque"},
                               "elitism": 1, "scenario": {"duration": 1.0}})
    again = TuningSpec.parse(json.loads(json.dumps(pareto.normalised())))
    assert again.normalised() == pareto.normalised() and again.elites == 1 and "selection" not in pareto.normalised()


def test_the_ga_unnamed_or_named_hashes_as_before():
    base = {"controller": "bsc", "scenario": {"duration": 1.0}}
    plain = TuningSpec.parse(base)
    named = TuningSpec.parse({**base, "optimizer": "ga"})
    assert named.content_hash() == plain.content_hash() and "optimizer" not in plain.normalised()
    assert plain.simulation_budget is None
    budgeted = TuningSpec.parse({**base, "budget": 900})
    assert budgeted.content_hash() != plain.content_hash() and budgeted.simulation_budget == 900


@pytest.mark.parametrize("document, field, fragment", [
    ({"optimizer": "pso"}, "optimizer", "does not match any of the expected tags"),
    ({"optimizer": {"type": "de", "strategy": "best9bin"}}, "optimizer.strategy", "allowed"),
    ({"optimizer": {"type": "cmaes", "sigma0": 0}}, "optimizer.sigma0", "greater than 0"),
    ({"optimizer": {"type": "tpe", "startup": 3}}, "optimizer.startup", "unknown field"),
    ({"optimizer": "random", "elitism": 1}, "elitism", "optimizer = \"ga\" only"),
    ({"optimizer": "cmaes", "mutation": {"sigma": 0.2}}, "mutation", "optimizer = \"ga\" only"),
    ({"optimizer": "nsga2", "selection": "rank"}, "selection", "optimizer = \"ga\" only"),
    ({"optimizer": {"type": "nsga2", "against": "rms_epose"}}, "optimizer.against", "allowed"),
    ({"budget": 0}, "budget", "greater than or equal to 1"),
    ({"budget": "900"}, "budget", "valid integer"),
])
def test_bad_optimizer_settings_name_the_field(document, field, fragment):
    with pytest.raises(SpecValidationError) as exc:
        TuningSpec.parse({"controller": "bsc", "scenario": {"duration": 1.0}, **document})
    errors = _fields(exc)
    assert field in errors, errors
    assert fragment in errors[field]["message"]
