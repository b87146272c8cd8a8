"""Comparison tables in the layout of Tables 5.10–5.15: rows = runs, columns = metrics, a reduction row.

The best (lowest) value of every metric column is marked; the "reduced by %" rows follow
`wmrlab.reports.reduction`. Which run a reduction row speaks for depends on `reduction`:

- "first": the first run over each other run, one row per other run — the thesis's layout when two runs
  are compared (its proposed controller first), with "X % more" where the first run is worse;
- "best": per column, the best run over each other run, one row per run that is not the best everywhere;
  every value is then ≥ 0 and the cell of the run that is itself the best is empty;
- "auto" (default): "first" for two runs, "best" for three or more; "none": no reduction rows.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Mapping, Sequence
from typing import Literal

from wmrlab.core.gains import CONTROLLER_LABELS
from wmrlab.core.metric_definitions import METRIC_DEFINITIONS, ranked_metrics
from wmrlab.errors import SpecError
from wmrlab.reports.compared_run import ComparedRun, LabelBy
from wmrlab.reports.columns import REALISM_DEFINITIONS, RMS_METRICS, metric_column, resolve_metrics, with_realism
from wmrlab.reports.describe import describe_scenario, label_key
from wmrlab.reports.reduction import reduction as reduce_by
from wmrlab.reports.table_model import Column, Row, Table, is_number

ReductionMode = Literal["auto", "first", "best", "none"]
GroupBy = Literal["scenario"] | None
REDUCTION_MODES = ("auto", "first", "best", "none")


def situation_key(scenario: Mapping) -> str:
    """sha256 of a normalised scenario without controller, gains and name: runs that differ only in the
    controller compare on equal terms and share this key."""
    data = {k: v for k, v in scenario.items() if k not in ("controller", "gains", "name")}
    return hashlib.sha256(json.dumps(data, sort_keys=True, separators=(",", ":")).encode()).hexdigest()


def run_labels(runs: Sequence[ComparedRun], label_by: LabelBy = "auto") -> list[str]:
    """Row labels. Runs that would share a label are told apart by their controller (`eight (BSC)`), and
    where that is not enough by their id (`BSC (#7)`)."""
    first = [run.default_label(label_by) for run in runs]
    labels = []
    for run, label in zip(runs, first):
        controller = CONTROLLER_LABELS.get(run.controller, run.controller)
        labels.append(f"{label} ({controller})" if first.count(label) > 1 and label != controller else label)
    out = []
    for run, label in zip(runs, labels):
        if labels.count(label) > 1:
            label = f"{label} (#{run.id})" if run.id is not None else f"{label} ({len(out) + 1})"
        out.append(label)
    return out


RANKED = frozenset(ranked_metrics())


def comparison_table(runs: Sequence[ComparedRun], metrics: str | Sequence[str] | None = None,
                     reduction: ReductionMode = "auto", label_by: LabelBy = "auto",
                     caption: str | None = None, key: str | None = None) -> Table:
    """One table of `runs` in the given order (see the module docstring for the reduction rows)."""
    if not runs:
        raise SpecError("runs", [], "a comparison needs at least one run")
    if reduction not in REDUCTION_MODES:
        raise SpecError("reduction", reduction, f"allowed: {', '.join(REDUCTION_MODES)}")
    keys = with_realism(resolve_metrics(metrics), (run.metrics for run in runs))
    labels = run_labels(runs, label_by)
    columns = (Column("run", "Run", kind="text"),) + tuple(metric_column(k) for k in keys)
    rows = [Row((label,) + tuple(_value(run, k) for k in keys), meta=_meta(run))
            for run, label in zip(runs, labels)]
    rows += _reduction_rows(runs, labels, keys, reduction)
    key = key or "compare-" + ("-".join(str(r.id) for r in runs) if all(r.id is not None for r in runs) else "runs")
    notes = tuple(f"{label} diverged at t = {run.diverged_at:g} s; its metrics cover the samples before."
                  for run, label in zip(runs, labels) if run.diverged_at is not None)
    notes += duration_warnings(runs, keys) + definition_notes(keys)
    return Table(key=label_key(key), caption=caption or _caption(runs, labels, keys), columns=columns,
                 rows=tuple(rows), label=label_key(key), notes=notes)


def comparison_tables(runs: Sequence[ComparedRun], metrics: str | Sequence[str] | None = None,
                      group_by: GroupBy = None, reduction: ReductionMode = "auto",
                      label_by: LabelBy = "auto") -> list[Table]:
    """One table, or with `group_by="scenario"` one per situation in order of first appearance."""
    if group_by is None:
        return [comparison_table(runs, metrics, reduction, label_by)]
    if group_by != "scenario":
        raise SpecError("group_by", group_by, "allowed: scenario")
    groups: dict[str, list[ComparedRun]] = {}
    for run in runs:
        group = run.scenario_key or (situation_key(run.scenario) if run.scenario else f"run-{run.id}")
        groups.setdefault(group, []).append(run)
    return [comparison_table(members, metrics, reduction, label_by, key=f"compare-{group[:12]}")
            for group, members in groups.items()]


def _value(run: ComparedRun, key: str) -> float | None:
    value = run.metrics.get(key)
    return float(value) if is_number(value) else None


def _meta(run: ComparedRun) -> dict:
    meta = {"run_id": run.id, "controller": run.controller}
    if run.name:
        meta["name"] = run.name
    if run.scenario_key:
        meta["scenario_key"] = run.scenario_key
    return meta


def _reduction_rows(runs: Sequence[ComparedRun], labels: list[str], keys: tuple[str, ...],
                    mode: ReductionMode) -> list[Row]:
    if len(runs) < 2 or mode == "none":
        return []
    if mode == "first" or (mode == "auto" and len(runs) == 2):
        first = runs[0]
        return [Row((f"reduced by % ({labels[0]} over {label})",)
                    + tuple(reduce_by(_value(first, k), _value(run, k)) if k in RANKED else None for k in keys),
                    kind="reduction", meta={"reference": first.id, "other": run.id})
                for run, label in zip(runs[1:], labels[1:])]
    best = {k: min((v for r in runs if (v := _value(r, k)) is not None), default=None) for k in keys}
    rows = []
    for run, label in zip(runs, labels):
        cells = tuple(None if k not in RANKED or _value(run, k) == best[k] else reduce_by(best[k], _value(run, k))
                      for k in keys)
        if any(c is not None for c in cells):
            rows.append(Row((f"reduced by % (best over {label})",) + cells, kind="reduction",
                            meta={"reference": "best", "other": run.id}))
    return rows


def duration_warnings(runs: Sequence[ComparedRun], keys: Sequence[str]) -> tuple[str, ...]:
    """ITAE weighs errors by t, so it grows with a run's duration: a warning when the runs' durations differ."""
    durations = sorted({float(r.scenario["duration"]) for r in runs if r.scenario and "duration" in r.scenario})
    if "itae" not in keys or len(durations) < 2:
        return ()
    return (f"Warning: ITAE compared across runs of different durations ({', '.join(f'{d:g} s' for d in durations)});"
            " it grows with the duration, so only runs of one duration compare.",)


def definition_notes(keys: Sequence[str]) -> tuple[str, ...]:
    """One line defining the metrics of the table (formula and unit)."""
    parts = []
    for key in keys:
        d = METRIC_DEFINITIONS.get(key)
        if d is not None:
            parts.append(f"{d.label}{f' ({d.unit})' if d.unit else ''}: {d.definition}")
        elif key in REALISM_DEFINITIONS:
            parts.append(REALISM_DEFINITIONS[key])
    return ("Definitions: " + "; ".join(parts) + ".",) if parts else ()


def _caption(runs: Sequence[ComparedRun], labels: list[str], keys: tuple[str, ...]) -> str:
    what = "RMS tracking errors" if set(keys) <= set(RMS_METRICS) else "Tracking metrics"
    if len(labels) > 4:
        names = f"{len(labels)} runs"
    else:
        names = labels[0] if len(labels) == 1 else ", ".join(labels[:-1]) + " and " + labels[-1]
    scenarios = {situation_key(r.scenario) for r in runs if r.scenario}
    where = describe_scenario(runs[0].scenario) if len(scenarios) == 1 and all(r.scenario for r in runs) else ""
    return f"{what} of {names}" + (f", {where}" if where else "")
