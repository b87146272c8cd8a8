"""A benchmark's figures as the API serves them: per optimizer a quartile band and the median of the report's
anytime curves, and the optimizers' mean ranks best first."""

from __future__ import annotations

from wmrlab.benchmark import BenchmarkSpec, benchmark_report
from wmrlab.benchmark.result import CellResult
from wmrlab.benchmark.tables import OPTIMIZER_LABELS
from wmrlab.reports.figures.benchmark import anytime_figure, ranks_figure

SPEC = BenchmarkSpec.parse({"controllers": ["bsc"], "scenarios": ["circle", "linear-origin"],
                            "optimizers": ["ga", "de", "random"], "budget": 20, "population": 10, "seeds": 3})


def _report():
    cells = []
    for scenario_index, scenario in enumerate(SPEC.scenarios):
        for rank, optimizer in enumerate(("de", "ga", "random")):  # de lowest, random highest everywhere
            for seed in (1, 2, 3):
                final = 1.0 + rank + 0.1 * seed + scenario_index
                cells.append(CellResult(controller="bsc", scenario=scenario, optimizer=optimizer, seed=seed,
                                        best_objective=final, best_gains={}, evaluations=20, elapsed=0.0,
                                        stopped_by="budget", diverged_best=False,
                                        anytime=[[10, final + 1.0], [20, final]]))
    return benchmark_report(SPEC, cells)


def test_the_anytime_figure_draws_the_reports_quartiles_and_median_per_optimizer():
    report = _report()
    curves = [c for c in report["anytime"] if c["scenario"] == "circle"]
    figure = anytime_figure(curves, "bsc", "circle", "itae", OPTIMIZER_LABELS)
    assert len(figure["data"]) == 3 * 3
    medians = {t["meta"]["optimizer"]: t for t in figure["data"] if t["meta"]["role"] == "median"}
    assert medians["de"]["y"][-1] == 1.2 and medians["random"]["y"][-1] == 3.2  # seeds 1.1, 1.2, 1.3 (+ rank)
    assert medians["ga"]["name"] == "GA" and figure["layout"]["yaxis"]["type"] == "log"
    assert "circle" in figure["layout"]["title"]["text"]


def test_the_ranks_figure_puts_the_best_optimizer_first():
    figure = ranks_figure(_report()["optimizer_tests"], OPTIMIZER_LABELS)
    (bars,) = figure["data"]
    assert bars["meta"]["optimizers"] == ["de", "ga", "random"] and bars["x"] == [1.0, 2.0, 3.0]
