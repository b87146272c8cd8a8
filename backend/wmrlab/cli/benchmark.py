"""`wmrlab benchmark SPEC`: every controller tuned by every optimizer over seeds, with a progress line on
stderr, the leaderboard and the significance tests on stdout."""

from __future__ import annotations

import json
import time
from pathlib import Path

import typer

from wmrlab.cli.output import print_json, write_output
from wmrlab.cli.progress import StatusLine, bar
from wmrlab.errors import SpecError

_BAR_WIDTH = 24


class CellProgress(StatusLine):
    """Cells done of the total, the cell just finished and the time left."""

    def __init__(self, stream=None, enabled: bool = True):
        super().__init__(stream, enabled)
        self.start = time.monotonic()

    def __call__(self, result, done: int, total: int) -> None:
        if not self.enabled:
            return
        elapsed = time.monotonic() - self.start
        left = elapsed / done * (total - done) if done else None
        self.draw(f"{bar(done / total, _BAR_WIDTH)} {done}/{total} tunings  {result.controller} "
                  f"{result.scenario} {result.optimizer} seed {result.seed}: {result.best_objective:.4g}  "
                  + ("eta -" if left is None else f"eta {left:.0f} s"))


def benchmark_command(
    spec_file: Path = typer.Argument(..., metavar="SPEC", help="Benchmark spec (.toml or .json) or "
                                     "preset:NAME; its scenario files are read relative to it."),
    as_json: bool = typer.Option(False, "--json", help="Print the whole result (cells, per-cell statistics, "
                                 "anytime curves, tests) as JSON on stdout."),
    out: Path | None = typer.Option(None, "--output", "-o", "--out", help="Write the whole result as JSON to "
                                    "this file."),
    fmt: str = typer.Option("markdown", "--format", help="Tables on stdout: markdown, csv, latex or json."),
    table: str = typer.Option("all", "--table", help="Which tables: leaderboard, optimizers, controllers, "
                              "all."),
    precision: int = typer.Option(4, "--precision", help="Decimals of the values."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="No progress line."),
    workers: int | None = typer.Option(None, "--workers", "-w", help="Processes tuning cells side by side, "
                                       "one numba thread each (default: one per core; 1: in this process)."),
) -> None:
    """Tune every controller with every optimizer at the same budget over seeds, and compare them."""
    from wmrlab.benchmark import BenchmarkSpec, benchmark_report
    from wmrlab.benchmark.pool import run_on_workers
    from wmrlab.benchmark.scenario_sources import inline_scenario_files
    from wmrlab.benchmark.tables import BENCHMARK_TABLES, render_benchmark
    from wmrlab.reports.render import check_table_format
    from wmrlab.scenario import load_document
    from wmrlab.scenario.presets import resolve

    check_table_format(fmt)
    if table not in BENCHMARK_TABLES:
        raise SpecError("--table", table, f"allowed: {', '.join(BENCHMARK_TABLES)}")
    if workers is not None and workers < 1:
        raise SpecError("--workers", workers, "at least 1")
    spec = BenchmarkSpec.parse(inline_scenario_files(load_document(spec_file), resolve(spec_file).parent))
    progress = CellProgress(enabled=not quiet)
    start = time.perf_counter()
    try:
        results, cancelled = run_on_workers(spec, workers, on_cell=progress)
    finally:
        progress.close()
    report = benchmark_report(spec, results, cancelled, elapsed=time.perf_counter() - start)
    if out is not None:
        write_output(out, json.dumps(report, indent=2) + "\n")
    if as_json:
        print_json(report)
        return
    typer.echo(render_benchmark(report, table, fmt, precision))
    if fmt == "markdown" and report["findings"]:
        typer.echo("\n" + "\n".join(f"- {finding['text']}" for finding in report["findings"]))
    typer.echo(f"\n{report['cells_done']} tunings, {report['simulations']:,} simulations in "
               f"{report['elapsed']:.1f} s ({report['simulations'] / max(report['elapsed'], 1e-9):,.0f} "
               "simulations per second)")
