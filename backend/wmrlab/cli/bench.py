"""`wmrlab bench`: speed figures of the core, each beside a baseline measured in the same run."""

from __future__ import annotations

import typer

from wmrlab.cli.output import format_table, print_json


def bench_command(
    as_json: bool = typer.Option(False, "--json", help="Print the figures as JSON."),
    quick: bool = typer.Option(False, "--quick", help="Fewer repetitions (for smoke tests)."),
) -> None:
    """Measure simulation and batch speed against a scipy solve_ivp baseline of the same model."""
    from wmrlab.benchmarks import run_benchmarks

    figures = run_benchmarks(quick=quick)
    if as_json:
        print_json(figures)
        return
    rows = [[f["name"], f["value"], f["unit"], f.get("baseline", "-"), f.get("ratio", "-"), f.get("note", "")]
            for f in figures["figures"]]
    typer.echo(format_table(["figure", "value", "unit", "baseline", "ratio", "note"], rows, align_left=1))
