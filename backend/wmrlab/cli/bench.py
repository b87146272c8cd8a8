"""`wmrlab bench`: speed figures of the core, each beside a baseline measured in the same run."""

from __future__ import annotations

import json
from pathlib import Path

import typer

from wmrlab.cli.output import emit, format_table
from wmrlab.errors import SpecError


def bench_command(
    as_json: bool = typer.Option(False, "--json", help="Print the figures as JSON."),
    quick: bool = typer.Option(False, "--quick", help="Fewer repetitions (for smoke tests)."),
    only: list[str] = typer.Option([], "--only", metavar="MODULE", help="Run only these benchmark modules (core, tuning, "
                                   "service, campaign, cli, plugins, realism, scaleout, benchmark, reliability); repeat "
                                   "the option for several. scaleout (1,000 jobs on the pool and on a Dask cluster), "
                                   "benchmark (the fair benchmark's wall time) and reliability (floods and streams "
                                   "against a loopback server) run only when named."),
    output: Path | None = typer.Option(None, "--output", "-o", help="Write the figures to this file instead "
                                       "of stdout."),
) -> None:
    """Measure simulation, batch and tuning speed, each beside a baseline measured in the same run."""
    from wmrlab.perf import MODULES, measure

    unknown = [name for name in only if name not in MODULES]
    if unknown:
        raise SpecError("--only", unknown[0], f"allowed: {', '.join(MODULES)}")
    figures = measure(quick=quick, only=tuple(only))
    if as_json:
        emit(json.dumps(figures, indent=2), output)
        return
    rows, notes = [], []
    for number, f in enumerate(figures["figures"], start=1):
        rows.append([str(number), f["name"], f["value"], f["unit"], f.get("baseline", "-"),
                     f.get("ratio", "-")])
        if f.get("note"):
            notes.append(f"[{number}] {f['note']}")
    text = format_table(["#", "figure", "value", "unit", "baseline", "ratio"], rows, align_left=2)
    emit(text + ("\n\n" + "\n".join(notes) if notes else ""), output)
