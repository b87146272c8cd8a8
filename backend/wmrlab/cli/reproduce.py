"""`wmrlab reproduce [--tune]`: the thesis's RMS tables with its gains (and with tuned gains), beside the
printed values. Markdown and LaTeX come from `wmrlab.thesis.tables` through `wmrlab.reports.render`."""

from __future__ import annotations

import json
from enum import Enum
from pathlib import Path
from typing import TYPE_CHECKING

import typer

from wmrlab.cli.output import emit, format_table

if TYPE_CHECKING:  # the thesis's runs (numba, scipy) are imported when the command runs, not at start-up
    from wmrlab.thesis import Reproduction, TunedReproduction
    from wmrlab.tuning import GenerationReport, TuningSpec


class ReportFormat(str, Enum):
    text = "text"
    json = "json"
    markdown = "markdown"
    latex = "latex"


def reproduce_command(
    as_json: bool = typer.Option(False, "--json", help="Rows as JSON (same as --format json)."),
    markdown: bool = typer.Option(False, "--markdown", help="Markdown tables (same as --format markdown)."),
    fmt: ReportFormat = typer.Option(ReportFormat.text, "--format", help="Output format (markdown and latex: "
                                     "the tables in the layout of `wmrlab export`)."),
    tune: bool = typer.Option(False, "--tune", help="First tune all three controllers with the thesis's GA "
                              "settings (experiments/tuning/) and show the tables for the tuned gains too."),
    realistic: bool = typer.Option(False, "--realistic", help="Tables 5.10–5.15 on the thesis robot with its DC "
                                   "motors and a sampled controller, with the thesis's gains and with gains tuned "
                                   "under the same layers at the thesis's GA budget (experiments/tuning/machine/)."),
    rate: float = typer.Option(100.0, "--rate", help="With --realistic: the controller's rate [Hz].", min=1.0),
    mujoco: bool = typer.Option(False, "--mujoco", help="With --realistic: also every run with MuJoCo as the plant, "
                                "on the thesis robot and on the TurtleBot3 Burger as built (needs wmrlab[mujoco])."),
    output: Path | None = typer.Option(None, "--output", "-o", help="Write the report to this file instead "
                                       "of stdout."),
) -> None:
    """Run every scenario of Tables 5.3–5.15 with the thesis's gains and compare with its values."""
    if as_json:
        fmt = ReportFormat.json
    elif markdown:
        fmt = ReportFormat.markdown
    if realistic:
        from wmrlab.cli.realistic_report import realistic_report

        emit(realistic_report(rate, fmt.value, mujoco), output)
        return
    from wmrlab.reports import render
    from wmrlab.thesis import reproduce, reproduction_tables, tuned_tables

    if tune:
        tuned = _reproduce_tuned()
        if fmt is ReportFormat.json:
            emit(json.dumps(tuned.as_dict(), indent=2), output)
        elif fmt in (ReportFormat.markdown, ReportFormat.latex):
            emit(render(tuned_tables(tuned), fmt.value), output)
        else:
            emit(_tuned_text(tuned), output)
        return
    result = reproduce()
    if fmt is ReportFormat.json:
        # A list of rows; the headline improvements are in the text, Markdown and LaTeX reports and /api/thesis.
        emit(json.dumps([r.as_dict() for r in result.rows], indent=2), output)
    elif fmt in (ReportFormat.markdown, ReportFormat.latex):
        emit(render(reproduction_tables(result), fmt.value), output)
    else:
        emit(_text(result), output)


def _reproduce_tuned() -> TunedReproduction:
    """The three GA runs with a progress line each on stderr, then the tables with the tuned gains."""
    from wmrlab.cli.tune import ProgressLine
    from wmrlab.core.gains import CONTROLLER_LABELS
    from wmrlab.thesis import reproduce_tuned

    bars: dict[str, ProgressLine] = {}

    def progress(spec: TuningSpec, report: GenerationReport) -> None:
        if spec.controller not in bars:
            for line in bars.values():
                line.close()
            label = f"{CONTROLLER_LABELS[spec.controller]:<9} "
            bars[spec.controller] = ProgressLine(spec.total_generations, label=label)
        bars[spec.controller](report)

    try:
        return reproduce_tuned(on_generation=progress)
    finally:
        for line in bars.values():
            line.close()


def _situation(row) -> list:
    """Table, controller, trajectory and initial pose (with a plain minus sign) of a row."""
    from wmrlab.reports.describe import format_pose

    return [row.table, row.label, row.trajectory, format_pose(row.initial_pose, minus="-")]


_HEADERS = ["table", "controller", "trajectory", "initial pose", "e_x [m]", "e_y [m]", "e_θ [rad]",
            "e_pose [m]", "thesis e_pose", "deviation"]


def _text(result: Reproduction) -> str:
    rows = [[*_situation(r), r.rms_ex, r.rms_ey, r.rms_eth, r.rms_epose, r.thesis[3],
             "-" if r.deviation[3] is None else f"{100 * r.deviation[3]:+.1f} %"] for r in result.rows]
    lines = [format_table(_HEADERS, rows, align_left=4), "", "Headline improvements of RMS e_pose:"]
    lines.append(format_table(["table", "comparison", "wmrlab", "thesis"],
                              [[h.table, h.title, f"{h.ours:.2f} %", f"{h.thesis:.2f} %"] for h in result.headlines],
                              align_left=2))
    return "\n".join(lines)


def _tuned_text(result: TunedReproduction) -> str:
    from wmrlab.core.gains import CONTROLLER_LABELS, gains_dict, thesis_gains

    objective_rows = [[CONTROLLER_LABELS[c], r.spec.objective, r.best_objective, result.thesis_objectives[c],
                       r.seed, r.stopped_by] for c, r in result.results.items()]
    objective_headers = ["controller", "objective", "tuned", "thesis gains", "seed", "stopped by"]
    names = list(dict.fromkeys(n for r in result.results.values() for n in r.best_gains))
    gains_headers = ["gain"] + [f"{CONTROLLER_LABELS[c]} {kind}" for c in result.results
                                for kind in ("tuned", "thesis")]
    gains_rows = []
    for name in names:
        row: list = [name]
        for c, r in result.results.items():
            row += [r.best_gains.get(name), gains_dict(thesis_gains(c)).get(name)]
        gains_rows.append(row)
    headers = ["table", "controller", "trajectory", "initial pose", "e_x [m]", "e_y [m]", "e_θ [rad]",
               "e_pose [m]", "e_pose thesis gains", "thesis e_pose"]
    rows = [[*_situation(r), *r.tuned, r.thesis_gains[3], r.thesis[3]] for r in result.rows]
    head_headers = ["table", "comparison", "tuned", "thesis gains", "thesis"]
    head_rows = [[h.table, h.title, f"{h.tuned:.2f} %", f"{h.thesis_gains:.2f} %", f"{h.thesis:.2f} %"]
                 for h in result.headlines]
    title = "RMS errors with the tuned gains (e_x … e_pose) beside the thesis's gains and its printed values"
    return "\n".join([
        "GA runs with the thesis's settings (objective on the tuning scenario):",
        format_table(objective_headers, objective_rows, align_left=2), "",
        format_table(gains_headers, gains_rows, align_left=1), "", title,
        format_table(headers, rows, align_left=4), "", "Headline improvements of RMS e_pose:",
        format_table(head_headers, head_rows, align_left=2),
    ])
