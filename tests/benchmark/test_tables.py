"""Benchmark exports: the leaderboard and the test tables in every format of reports.render."""

from __future__ import annotations

import csv
import io

import pytest

from wmrlab.benchmark.tables import benchmark_tables, render_benchmark
from tests.benchmark.test_statistics import cell
from wmrlab.benchmark import BenchmarkSpec, benchmark_report


@pytest.fixture
def report():
    spec = BenchmarkSpec.parse({"controllers": ["bsc_pid", "bsc_npid"], "scenarios": ["linear-origin"],
                                "optimizers": ["ga", "de", "random"], "seeds": 4})
    cells = [cell(c, "linear-origin", o, seed, best=(1 if c == "bsc_pid" else 2) + 0.1 * seed + 0.01 * i)
             for i, o in enumerate(("ga", "de", "random")) for c in ("bsc_pid", "bsc_npid") for seed in range(1, 5)]
    return benchmark_report(spec, cells)


def test_the_leaderboard_has_one_row_per_cell_in_csv(report):
    text = render_benchmark(report, "leaderboard", "csv")
    rows = list(csv.reader(io.StringIO(text)))
    assert len(rows) == 1 + 6 and rows[0][:3] == ["scenario", "controller", "optimizer"]
    first = rows[1]
    assert first[1] == "BSC+PID" and float(first[3]) == pytest.approx(1.25)  # median of 1.1 … 1.4


def test_latex_and_markdown_carry_every_table(report):
    latex = render_benchmark(report, "all", "latex")
    assert latex.count(r"\begin{table}") == 3 and r"\toprule" in latex and "Friedman" in latex
    markdown = render_benchmark(report, "controllers", "markdown")
    assert "BSC+PID" in markdown and "| yes |" in markdown
    assert [t.key for t in benchmark_tables(report)] == ["leaderboard", "optimizer-tests", "controller-tests"]


def test_the_latex_tables_compile(report, tmp_path):
    from tests.reports.latex_compile import compile_latex

    log = compile_latex(render_benchmark(report, "all", "latex"), tmp_path)  # fails the test if pdflatex fails
    assert "Missing character" not in log  # χ², ×, … typeset, none dropped
