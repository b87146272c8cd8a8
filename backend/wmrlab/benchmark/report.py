"""A benchmark's whole result: its cells, per-cell statistics, anytime curves, the significance tests and their
findings in words."""

from __future__ import annotations

from collections.abc import Sequence

from wmrlab.benchmark.findings import benchmark_findings
from wmrlab.benchmark.result import CellResult
from wmrlab.benchmark.spec import BenchmarkSpec
from wmrlab.benchmark.statistics import anytime_curves, cell_summaries, controller_tests, optimizer_tests


def benchmark_report(spec: BenchmarkSpec, results: Sequence[CellResult], cancelled: bool = False,
                     elapsed: float | None = None) -> dict:
    """Everything the command prints, the service stores and the dashboard draws, as plain JSON values."""
    done = len(results)
    fronts = [r for r in results if r.front is not None]
    simulations = sum(r.evaluations for r in results)
    results = [r for r in results if r.front is None]  # the statistics compare single-objective tunings
    summaries = cell_summaries(results)
    report = {
        "spec": spec.normalised(),
        "complete": done == spec.cell_count and not cancelled,
        "cells_done": done,
        "cells_total": spec.cell_count,
        "simulations": simulations,
        "elapsed": elapsed,
        "tuning_seconds": sum(r.elapsed for r in results + fronts),
        "summaries": summaries,
        "anytime": anytime_curves(results, spec.budget, spec.population),
        "optimizer_tests": optimizer_tests(summaries, spec.alpha) if summaries else None,
        "controller_tests": controller_tests(results, spec.alpha),
        "pareto": [{"controller": r.controller, "scenario": r.scenario, "objective": spec.objective,
                    "against": spec.pareto, "front": r.front} for r in fronts],
        "cells": [r.as_dict() for r in results + fronts],
    }
    report["findings"] = benchmark_findings(report)
    return report
