"""Running a benchmark: every cell at its budget, deterministic, chunked alike, resumed without redoing
finished cells, cancellable; a cell is exactly the tuning of its spec."""

from __future__ import annotations

import numpy as np
import pytest

from wmrlab.benchmark import BenchmarkSpec, benchmark_report, run_benchmark
from wmrlab.benchmark.runner import run_chunk
from wmrlab.tuning import run_tuning
from wmrlab.tuning.pareto import non_dominated

SMALL = {"controllers": ["bsc"], "scenarios": ["linear-origin", "circle+disturbance"], "optimizers": ["ga", "de"],
         "budget": 25, "population": 10, "seeds": 2}


@pytest.fixture(scope="module")
def spec():
    return BenchmarkSpec.parse(SMALL)


@pytest.fixture(scope="module")
def full(spec):
    return run_benchmark(spec)


def test_every_cell_spends_the_budget_in_order(spec, full):
    results, cancelled = full
    assert not cancelled and [(r.controller, r.scenario, r.optimizer, r.seed) for r in results] == spec.cells()
    assert all(r.evaluations == 25 and r.stopped_by == "budget" for r in results)
    assert all(r.anytime[-1] == [25, r.best_objective] for r in results)


def test_a_cell_is_the_tuning_of_its_spec(spec, full):
    results, _ = full
    last = results[-1]
    direct = run_tuning(spec.cell_spec(last.controller, last.scenario, last.optimizer, last.seed))
    assert direct.best_gains == last.best_gains and direct.best_objective == last.best_objective


def test_chunks_and_resumption_give_the_same_results_without_redoing_cells(spec, full):
    results, _ = full
    tuned = []

    def counting(spec_, cells):
        tuned.extend(cells)
        return run_chunk(spec_, cells)

    resumed, cancelled = run_benchmark(spec, done=results[:3], chunk_size=3, map_chunk=counting)
    assert not cancelled and len(tuned) == len(results) - 3
    assert set(tuned).isdisjoint({(r.controller, r.scenario, r.optimizer, r.seed) for r in results[:3]})
    assert [r.as_dict() | {"elapsed": 0} for r in resumed] == [r.as_dict() | {"elapsed": 0} for r in results]


def test_cancellation_between_chunks_keeps_what_is_done(spec):
    polls = []
    results, cancelled = run_benchmark(spec, chunk_size=2, should_stop=lambda: polls.append(1) or len(polls) > 1)
    assert cancelled and len(results) == 2
    report = benchmark_report(spec, results, cancelled)
    assert not report["complete"] and report["cells_done"] == 2 and report["cells_total"] == 8


def test_the_report_summarises_every_cell(spec, full):
    results, _ = full
    report = benchmark_report(spec, results, elapsed=1.0)
    assert report["complete"] and report["simulations"] == 8 * 25
    assert len(report["summaries"]) == 4 and len(report["anytime"]) == 4
    for curve in report["anytime"]:
        medians = [m for m in curve["median"] if m is not None]
        assert all(b <= a for a, b in zip(medians, medians[1:]))  # best so far never rises
    assert report["optimizer_tests"]["blocks"] == 2 and len(report["controller_tests"]) == 2


def test_pareto_cells_add_one_front_per_controller_and_scenario_outside_the_statistics(spec, full):
    with_fronts = BenchmarkSpec.parse({**SMALL, "pareto": "peak_torque"})
    assert with_fronts.cell_count == spec.cell_count + 2
    assert with_fronts.cells()[-2:] == [("bsc", "linear-origin", "nsga2", 1), ("bsc", "circle+disturbance", "nsga2", 1)]
    results, _ = run_benchmark(with_fronts, done=full[0])  # the single-objective cells are done already
    report = benchmark_report(with_fronts, results)
    assert report["complete"] and report["cells_done"] == 10
    assert report["summaries"] == benchmark_report(spec, full[0])["summaries"]
    for entry in report["pareto"]:
        points = np.array([[p["itae"], p["peak_torque"]] for p in entry["front"]])
        assert len(points) >= 1 and non_dominated(points).all() and entry["against"] == "peak_torque"
