"""`wmrlab campaign SPEC`: a robustness campaign with a progress bar on stderr and a summary table."""

from __future__ import annotations

import json
import time
from pathlib import Path
from typing import TYPE_CHECKING

import typer

from wmrlab.cli.output import format_table, print_json, write_output
from wmrlab.cli.progress import StatusLine, bar
from wmrlab.errors import SpecError

if TYPE_CHECKING:  # imported when the command runs, not at start-up
    from wmrlab.campaigns import CampaignResult, CampaignSpec

_BAR_WIDTH = 24


class ProgressBar(StatusLine):
    """Simulations done of the total, rate and time left: redrawn in place on a terminal, a line per
    update (at most one a second) otherwise."""

    def __init__(self, label: str = "", stream=None, enabled: bool = True):
        super().__init__(stream, enabled)
        self.label = label
        self._last = -1.0

    def __call__(self, done: int, total: int, elapsed: float) -> None:
        if not self.enabled or (not self.tty and done < total and time.monotonic() - self._last < 1.0):
            return
        self._last = time.monotonic()
        fraction = done / total if total else 1.0
        rate = done / elapsed if elapsed > 0 else 0.0
        left = (total - done) / rate if rate > 0 else None
        self.draw(f"{self.label}{bar(fraction, _BAR_WIDTH)} {done}/{total} simulations "
                  f"{100 * fraction:5.1f} %  {rate:,.0f}/s  " + ("eta -" if left is None else f"eta {left:.1f} s"))


def campaign_command(
    spec_file: Path = typer.Argument(..., metavar="SPEC", help="Campaign spec (.toml or .json) or preset:NAME."),
    as_json: bool = typer.Option(False, "--json", help="Print the result (summary, seed, controllers, spec) as "
                                 "JSON on stdout; with --samples, every sample's parameters and metrics too."),
    samples: bool = typer.Option(False, "--samples", help="With --json: include the per-sample rows."),
    metric: str | None = typer.Option(None, "--metric", "-m", help="Summarise this metric instead of the spec's "
                                      "(rms_epose, itae, iae, ise, peak_torque, …)."),
    seed: int | None = typer.Option(None, "--seed", help="Override the spec's seed."),
    tune: bool = typer.Option(False, "--tune", help="First tune the [tuning] table's controller against the "
                              "campaign (robust GA), then run the campaign with the tuned gains beside the others."),
    out: Path | None = typer.Option(None, "--output", "-o", "--out", help="Write the full result (with every "
                                    "sample) as JSON to this file; `wmrlab export campaign --file` reads it."),
    quiet: bool = typer.Option(False, "--quiet", "-q", help="No progress bar."),
) -> None:
    """Run a robustness campaign: every controller on every sample of a grid or random draws."""
    from wmrlab.campaigns import CampaignSpec, run_campaign
    from wmrlab.campaigns.runner import fresh_seed
    from wmrlab.core.metrics import METRIC_NAMES, REALISM_METRIC_NAMES
    from wmrlab.scenario import load_document
    from wmrlab.scenario.presets import resolve

    spec_file = resolve(spec_file)
    allowed = METRIC_NAMES + REALISM_METRIC_NAMES  # the realism ones for campaigns on the machine
    if metric is not None and metric not in allowed:
        raise SpecError("--metric", metric, f"allowed: {', '.join(allowed)}")
    data = load_document(spec_file)
    if seed is not None:
        data["seed"] = seed
    spec = CampaignSpec.parse(data, base_dir=spec_file.parent)
    if spec.seed is None:
        spec = spec.with_seed(fresh_seed())
    tuning = None
    if tune:
        spec, tuning = _tuned(spec, quiet)
    progress = ProgressBar(enabled=not quiet)
    try:
        result = run_campaign(spec, on_progress=progress)
    finally:
        progress.close()
    if out is not None:
        document = result.as_dict(include_samples=True)
        if tuning is not None:
            document["tuning"] = tuning.as_dict()
        write_output(out, json.dumps(document) + "\n")
    if as_json:
        document = result.as_dict(include_samples=samples)
        document["summary"] = result.summary(metric)
        if tuning is not None:
            document["tuning"] = tuning.as_dict()
        print_json(document)
        return
    typer.echo(text_summary(result, metric, tuning))


def _tuned(spec: CampaignSpec, quiet: bool):
    from wmrlab.campaigns.robust import run_robust_tuning, with_tuned
    from wmrlab.cli.tune import ProgressLine

    if spec.tuning is None:
        raise SpecError("--tune", True, "the campaign has no [tuning] table (see wmrlab.campaigns.robust_spec)")
    line = ProgressLine(spec.tuning.spec.total_generations, label="robust tuning ", enabled=not quiet)
    try:
        tuning = run_robust_tuning(spec, on_generation=line)
    finally:
        line.close()
    return with_tuned(spec, tuning), tuning


def text_summary(result: CampaignResult, metric: str | None = None, tuning=None) -> str:
    from wmrlab.campaigns.quantities import QUANTITIES

    spec = result.spec
    summary = result.summary(metric)
    metric = summary["metric"]
    varied = ", ".join(f"{q['name']} ({'grid' if q['grid'] else 'random'})" for q in summary["quantities"])
    lines = [spec.name or "campaign",
             f"{summary['samples']} samples × {len(spec.controllers)} controllers = {result.evaluations} simulations "
             f"in {result.elapsed:.2f} s" + (f" (seed {result.seed})" if spec.vary.random_axes() else "")
             + ("" if result.complete else ", cancelled"),
             f"varied: {varied}", ""]
    if tuning is not None:
        lines += [f"robust tuning of {tuning.target} ({tuning.statistic} {tuning.result.spec.objective} over "
                  f"{len(tuning.subset)} samples): {tuning.start_objective:.6g} with its gains, "
                  f"{tuning.result.best_objective:.6g} tuned ({tuning.result.stopped_by}, "
                  f"{tuning.result.evaluations} evaluations)", ""]
    rows = []
    for entry in summary["controllers"]:
        stats = entry["statistics"][metric] or {}
        rows.append([entry["label"], f"{100 * entry['diverged']:.1f} %", stats.get("mean"), stats.get("std"),
                     stats.get("p5"), stats.get("p50"), stats.get("p95"), stats.get("max")])
    lines.append(f"{metric} (runs that did not diverge)")
    lines.append(format_table(["controller", "diverged", "mean", "std", "p5", "median", "p95", "max"], rows))
    band = summary.get("band")
    if band:
        unit = QUANTITIES[band["quantity"]].unit
        lines += ["", f"band: {band['description']}"]
        rows = [[c["label"], "inside throughout" if c["leaves_at"] is None else f"{c['leaves_at']:g} {unit}",
                 "-" if c["last_inside"] is None else f"{c['last_inside']:g} {unit}", c["limits"][1]]
                for c in band["controllers"]]
        lines.append(format_table(["controller", f"leaves at {band['quantity']}", "last inside", "limit"], rows))
    lines += ["", f"worst case per controller ({metric})"]
    rows = []
    for entry in summary["controllers"]:
        worst = entry["worst"][0] if entry["worst"] else None
        if worst is None:
            continue
        value = f"diverged at {worst['diverged_at']:g} s" if worst["diverged"] else worst["value"]
        parameters = ", ".join(f"{k.split('.')[-1]} {v:.4g}" for k, v in worst["parameters"].items())
        rows.append([entry["label"], worst["sample"], value, parameters])
    lines.append(format_table(["controller", "sample", metric, "parameters"], rows, align_left=1))
    return "\n".join(lines)
