"""Benchmark specs: the defaults (every registered controller, the whole suite, five optimizers, 10 seeds at
the thesis's budget) and errors that name the field."""

from __future__ import annotations

import pytest

from wmrlab.core.gains import CONTROLLERS
from wmrlab.benchmark import BenchmarkSpec
from wmrlab.benchmark.suite import SHAPES, suite_names, suite_scenario
from wmrlab.scenario import ScenarioSpec, SpecValidationError


def test_defaults_cover_every_compiled_controller_the_suite_and_five_optimizers():
    from wmrlab.core import controllers

    spec = BenchmarkSpec.parse({})
    compiled = [name for name in CONTROLLERS if controllers.get(name).compiled]
    assert spec.controllers == compiled and {"bsc", "bsc_pid", "bsc_npid"} <= set(compiled)
    assert spec.scenarios == list(suite_names()) and len(spec.scenarios) == 2 * len(SHAPES)
    assert spec.optimizer_names == ["ga", "de", "cmaes", "tpe", "random"]
    assert (spec.seeds, spec.budget, spec.population) == (10, 900, 30)
    assert spec.cell_count == len(compiled) * 2 * len(SHAPES) * 5 * 10 == len(spec.cells())


def test_a_python_level_controller_is_benchmarked_only_when_named():
    from wmrlab.core import controllers

    slow = [c.name for c in controllers.all() if not c.compiled]
    assert "nmpc" in slow and not set(slow) & set(BenchmarkSpec.parse({}).controllers)
    assert BenchmarkSpec.parse({"controllers": ["nmpc", "bsc"]}).controllers == ["nmpc", "bsc"]


def test_every_cell_is_a_tuning_at_the_shared_budget():
    spec = BenchmarkSpec.parse({"optimizers": ["de", {"type": "cmaes", "sigma0": 0.2}], "budget": 300})
    tuning = spec.cell_spec("bsc_npid", "eight-p1_2_90+disturbance", "cmaes", 4)
    assert tuning.simulation_budget == 300 and tuning.seed == 4 and tuning.optimizer.sigma0 == 0.2
    scenario, _ = tuning.scenarios[0]
    assert scenario.initial_pose[:2] == (1.0, 2.0)
    assert (scenario.disturbance.amplitude, scenario.disturbance.frequency) == (4.0, 2.0)


@pytest.mark.parametrize("name", suite_names())
def test_every_suite_scenario_is_a_valid_scenario(name):
    scenario = ScenarioSpec.parse({**suite_scenario(name), "controller": "bsc"})
    amplitude = 4.0 if name.endswith("+disturbance") else 0.0
    assert scenario.duration <= 20.0 and scenario.disturbance.amplitude == amplitude


@pytest.mark.parametrize("document, field", [
    ({"controllers": ["bsc", "lqr"]}, "controllers.1"),
    ({"scenarios": ["linear-origin", "spiral"]}, "scenarios.1"),
    ({"optimizers": ["nsga2"]}, "optimizers.0"),
    ({"optimizers": ["ga", "ga"]}, "optimizers"),
    ({"optimizers": [{"type": "de", "strategy": "best9bin"}]}, "optimizers.0.strategy"),
    ({"seeds": 0}, "seeds"),
    ({"budget": 0}, "budget"),
    ({"population": 4}, "population"),
    ({"extra": 1}, "extra"),
])
def test_bad_fields_are_named(document, field):
    with pytest.raises(SpecValidationError) as exc:
        BenchmarkSpec.parse(document)
    assert field in [e["field"] for e in exc.value.errors], exc.value.errors


def test_the_shipped_presets_parse():
    from wmrlab.paths import experiments_dir
    from wmrlab.scenario import load_document

    default = BenchmarkSpec.parse(load_document(experiments_dir() / "benchmarks" / "default.toml"))
    assert default.cell_count == BenchmarkSpec.parse({}).cell_count
    quick = BenchmarkSpec.parse(load_document(experiments_dir() / "benchmarks" / "quick.toml"))
    assert quick.cell_count == 2 * 2 * 3 * 5
