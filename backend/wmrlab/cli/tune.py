"""`wmrlab tune SPEC`: GA tuning of a controller's gains with a progress line on stderr."""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING

import typer

from wmrlab.cli.output import format_table, print_json, write_output
from wmrlab.cli.progress import StatusLine, bar

if TYPE_CHECKING:  # the tuning stack (numba, scipy, pygad) is imported when a command runs, not at start-up
    from wmrlab.tuning import GenerationReport, TuningResult

_BAR_WIDTH = 20
_SHOWN_METRICS = ("rms_ex", "rms_ey", "rms_eth", "rms_epose", "itae", "iae", "ise", "peak_epose",
                  "settling_time", "peak_torque", "control_energy")


class ProgressLine(StatusLine):
    """One line on stderr per generation: redrawn in place on a terminal, appended otherwise."""

    def __init__(self, total: int, label: str = "", stream=None, enabled: bool = True, budget: int | None = None):
        super().__init__(stream, enabled)
        self.total = total
        self.label = label
        self.budget = budget

    def __call__(self, report: GenerationReport) -> None:
        if not self.enabled:
            return
        eta = "-" if report.eta is None else f"{report.eta:.1f} s"
        if self.budget is None:
            done = min(report.generation / self.total, 1.0) if self.total else 1.0
            count = f"generation {report.generation:>{len(str(self.total))}}/{self.total}"
        else:
            done = min(report.evaluations / self.budget, 1.0)
            count = f"simulations {report.evaluations:>{len(str(self.budget))}}/{self.budget}"
        line = f"{self.label}{count} {bar(done, _BAR_WIDTH)} best {report.best:.6g}  eta {eta}"
        if report.diverged:
            line += f"  diverged {report.diverged}"
        self.draw(line)


def tune_command(
    spec_file: Path = typer.Argument(..., metavar="SPEC", help="Tuning spec (.toml or .json) or preset:NAME."),
    as_json: bool = typer.Option(False, "--json", help="Print best gains, objective, history and metrics as "
                                 "JSON on stdout. `metrics` holds the metrics of the tuned gains (keyed by "
                                 "scenario name when the spec has several scenarios)."),
    seed: int | None = typer.Option(None, "--seed", help="Override the spec's seed."),
    out: Path | None = typer.Option(None, "--output", "-o", "--out", help="Write the full result (spec, "
                                    "history with gains) as JSON to this file."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="No progress line."),
) -> None:
    """Tune a controller's gains on the spec's scenario(s): the GA (pygad) or the spec's `optimizer`."""
    from wmrlab.core.gains import gains_dict, thesis_gains
    from wmrlab.scenario import load_document
    from wmrlab.scenario.presets import resolve
    from wmrlab.tuning import TuningSpec, run_tuning
    from wmrlab.tuning.runner import objective_of

    spec_file = resolve(spec_file)
    data = load_document(spec_file)
    if seed is not None:
        data["seed"] = seed
    spec = TuningSpec.parse(data, base_dir=spec_file.parent)
    leaders = _leaders(spec)
    progress = ProgressLine(spec.total_generations, enabled=not quiet, budget=spec.simulation_budget)
    try:
        result = run_tuning(spec, on_generation=progress, objective=leaders)
    finally:
        progress.close()
    validation = _validation(spec, result, leaders)
    if out is not None:
        full = {**result.as_dict(), **({} if validation is None else {"validation": validation})}
        write_output(out, json.dumps(full, indent=2) + "\n")
    thesis = gains_dict(thesis_gains(spec.controller))
    if as_json:
        summary = json_summary(result, objective_of(spec, thesis))
        print_json(summary if validation is None else {**summary, "validation": validation})
        return
    typer.echo(text_summary(result, thesis) + ("" if validation is None else "\n\n" + validation_text(validation)))


def _leaders(spec):
    """With `[validate]` (and one objective): the spec's objective keeping the best distinct gain sets."""
    from wmrlab.tuning.optimizer_spec import MULTI_OBJECTIVE

    if spec.validate_in is None or spec.optimizer.type in MULTI_OBJECTIVE:
        return None
    from wmrlab.core.engines import engine_module
    from wmrlab.tuning.leaders import Leaders
    from wmrlab.tuning.objective import PopulationObjective

    engine_module(spec.validate_in.engine)  # one line naming the extra before the tuning, not after it
    return Leaders(PopulationObjective.for_spec(spec), spec.controller, spec.objective)


def _validation(spec, result: TuningResult, leaders) -> dict | None:
    if spec.validate_in is None or not result.history:
        return None
    from wmrlab.tuning.validation import validate_tuning

    found = (result.front or []) + (leaders.entries() if leaders is not None else [])
    return validate_tuning(spec, [r.as_dict() for r in result.history], found)


def validation_text(validation: dict) -> str:
    """The `[validate]` outcome: per gain set both objectives and their ratio, then Spearman's rho."""
    engine, metric = validation["engine"], validation["objective"]
    rows = [[i + 1, e["wmrlab"], e[engine], "—" if e["ratio"] is None else f"{e['ratio']:.3f}"]
            for i, e in enumerate(validation["sets"])]
    rho = validation["spearman"]
    return "\n".join([f"Validated in {engine}: the {len(rows)} best distinct gain sets",
                      format_table(["set", f"{metric} wmrlab", f"{metric} {engine}", "ratio"], rows),
                      f"Spearman rank correlation: {'—' if rho is None else f'{rho:.3f}'} "
                      f"({validation['elapsed']:.2f} s)"])


def json_summary(result: TuningResult, thesis_objective: float) -> dict:
    """The `--json` document: best_gains, best_objective, history, metrics, and some context."""
    entries = result.metrics
    names = [e["name"] for e in entries]
    keys = [n if names.count(n) == 1 else f"{n} ({i + 1})" for i, n in enumerate(names)]
    metrics = entries[0]["metrics"] if len(entries) == 1 else {k: e["metrics"] for k, e in zip(keys, entries)}
    return {
        "best_gains": result.best_gains,
        "best_objective": result.best_objective,
        "history": [{"generation": r.generation, "best": r.best, "mean": r.mean, "worst": r.worst}
                    for r in result.history],
        "metrics": metrics,
        "controller": result.spec.controller,
        "objective": result.spec.objective,
        "thesis_gains_objective": thesis_objective,
        "seed": result.seed,
        "stopped_by": result.stopped_by,
        "evaluations": result.evaluations,
        "elapsed": result.elapsed,
        "scenarios": [{k: e[k] for k in ("name", "weight", "content_hash", "objective")} for e in entries],
    }


def text_summary(result: TuningResult, thesis: dict[str, float]) -> str:
    from wmrlab.core.gains import CONTROLLER_LABELS
    from wmrlab.tuning.runner import objective_of, scenario_metrics

    spec = result.spec
    bounds = spec.full_bounds()
    title = spec.name or f"{CONTROLLER_LABELS[spec.controller]}, {spec.objective}"
    lines = [title, f"stopped by {result.stopped_by} after generation {result.history[-1].generation}: "
             f"{result.evaluations} evaluations in {result.elapsed:.2f} s (seed {result.seed})", ""]
    rows = [[name, value, f"[{bounds[name][0]:g}, {bounds[name][1]:g}]", thesis[name]]
            for name, value in result.best_gains.items()]
    lines.append(format_table(["gain", "tuned", "bounds", "thesis"], rows, align_left=1))
    lines += ["", f"{spec.objective}: {result.best_objective:.6g} tuned, "
              f"{objective_of(spec, thesis):.6g} with the thesis's gains"]
    if result.diverged_best:
        lines.append("every individual diverged: the objective is the divergence penalty")
    for tuned, baseline in zip(result.metrics, scenario_metrics(spec, thesis)):
        lines += ["", f"{tuned['name']} (weight {tuned['weight']:g})"]
        rows = [[name, tuned["metrics"][name], baseline["metrics"][name]] for name in _SHOWN_METRICS]
        lines.append(format_table(["metric", "tuned", "thesis gains"], rows, align_left=1))
        lines += bound_lines(tuned)
        if tuned["metrics"]["diverged"]:
            lines.append(f"the tuned gains diverge at t = {tuned['metrics']['diverged_at']:g} s")
    return "\n".join(lines)


def bound_lines(entry: dict) -> list[str]:
    """"physical bound ≥ 0.304 m (…); the tuned gains are 1.57× the bound" under torque limits, else none."""
    bound = entry.get("physical_bound") or {}
    value = bound.get("rms_epose")
    if value is None:
        return []
    line = (f"physical bound ≥ {value:.3f} m (no controller does better under τ_max "
            f"{bound['torque_limit']:g} N·m)")
    if value > 0:
        line += f"; the tuned gains are {entry['metrics']['rms_epose'] / value:.2f}× the bound"
    return [line]
