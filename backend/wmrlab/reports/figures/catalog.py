"""Every figure by its kind, built from the run records (with their series) or the tuning record it is handed:
what `GET /api/figures` serves to the dashboard and what `wmrlab export figure` / `GET /api/export/figure`
render to SVG, PDF and PNG. The callers read the records (the storage layer's `selection`)."""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import Any

from wmrlab.errors import SpecError
from wmrlab.records.runs import StoredRun
from wmrlab.records.tunings import TuningRecord
from wmrlab.reports.compared_run import ComparedRun
from wmrlab.reports.differences import run_labels
from wmrlab.reports.figures.compare import RUN_FIGURES, Figure
from wmrlab.reports.figures.convergence import convergence_figure
from wmrlab.reports.figures.groups import GROUPED_KINDS, check_grouping, group_runs, grouped_figure
from wmrlab.reports.figures.loading import MAX_POINTS, downsampled, figure_run, figure_runs
from wmrlab.reports.figures.runs import styled
from wmrlab.reports.figures.pareto_fronts import pareto_figure, tuning_fronts
from wmrlab.reports.figures.window import TimeWindow
from wmrlab.reports.run_series import figure_series

RUN_KINDS = tuple(RUN_FIGURES)
TUNING_KINDS = ("convergence", "pareto")
KINDS = (*RUN_KINDS, *TUNING_KINDS)
TIME_KINDS = ("errors", "velocities", "torques", "machine")
FULL_RESOLUTION = 2**62  # samples per trace: every stored sample (group statistics are taken on them)


def check_kinds(kinds: Sequence[str] | str, allowed: Sequence[str] = KINDS) -> list[str]:
    """`path,errors` or ["path", "errors"] → the kinds in order; `all` is every kind of `allowed`."""
    names = [k.strip() for k in kinds.split(",") if k.strip()] if isinstance(kinds, str) else list(kinds)
    if names == ["all"]:
        return list(allowed)
    unknown = [k for k in names if k not in allowed]
    if unknown or not names:
        raise SpecError("kind", unknown[0] if unknown else "", f"allowed: {', '.join(allowed)} or all")
    return list(dict.fromkeys(names))


def run_figures(stored: Iterable[StoredRun], kinds: Sequence[str] = RUN_KINDS, window: TimeWindow = TimeWindow(),
                max_points: int = MAX_POINTS, group: str | None = None,
                path_window: TimeWindow | None = None) -> dict[str, Figure]:
    """The figures of the runs handed (in that order), each cut to `window` (the path to `path_window` when
    one is handed: a paper's path spans the whole run); with `group` (controller or scenario) the time figures
    draw each group's mean ± 1σ instead of every run."""
    kinds = check_kinds(kinds, RUN_KINDS)
    if group is not None:
        check_grouping(group)
    path_window = window if path_window is None or "path" not in kinds else path_window
    grouping = group is not None and any(k in GROUPED_KINDS for k in kinds)  # statistics on every sample
    loaded, paths = _loaded(stored, window, path_window, FULL_RESOLUTION if grouping else max_points, max_points)
    groups = None
    if grouping:
        groups = group_runs(loaded, group, max_points)
        loaded = [downsampled(r, max_points) for r in loaded]
    labels = run_labels([ComparedRun(id=r.id, controller=r.controller, scenario=r.scenario, gains=r.gains,
                                      tuning_id=r.tuning_id) for r in loaded])
    runs = styled(loaded, [labels[r.id] for r in loaded])
    path_runs = runs if paths is None else styled(paths, [labels[r.id] for r in paths])
    figures = {}
    for kind in kinds:
        if groups is not None and kind in GROUPED_KINDS:
            figures[kind] = windowed(grouped_figure(kind, groups), kind, window)
        elif kind == "path":
            figures[kind] = windowed(RUN_FIGURES[kind](path_runs), kind, path_window)
        else:
            figures[kind] = windowed(RUN_FIGURES[kind](runs), kind, window)
    return figures


def _loaded(stored: Iterable[StoredRun], window: TimeWindow, path_window: TimeWindow, resolution: int,
            max_points: int):
    """The runs cut to `window` at `resolution`, and, when `path_window` differs, cut to it too (None else),
    in one pass: each run's series is read once."""
    if path_window == window:
        return figure_runs(stored, window, resolution), None
    cut, paths = [], []
    for run in stored:
        series = figure_series(run)
        cut.append(figure_run(run.record, series, window, resolution))
        paths.append(figure_run(run.record, series, path_window, max_points))
    return cut, paths


def tuning_figure(record: TuningRecord, log: bool = True) -> Figure:
    """The tuning's convergence: best and mean objective per generation."""
    return convergence_figure(record.history, str(record.spec.get("objective", "itae")),
                              record.spec.get("generations"), log=log)


def tuning_pareto_figure(record: TuningRecord) -> Figure:
    """The Pareto front of an NSGA-II tuning; SpecError naming `kind` for a tuning without one."""
    fronts, objective, against = tuning_fronts(record.controller, record.spec, record.result)
    if not fronts:
        raise SpecError("kind", "pareto",
                        f"tuning {record.id} has no Pareto front (its optimizer is not NSGA-II)")
    return pareto_figure(fronts, objective, against)


def tuning_figures(record: TuningRecord, kinds: Sequence[str] | str = "convergence") -> dict[str, Figure]:
    """A tuning's figures by kind: its convergence and, after NSGA-II, its Pareto front (`all`: those it
    has)."""
    if kinds == "all" or kinds == ["all"]:
        has_front = bool(tuning_fronts(record.controller, record.spec, record.result)[0])
        kinds = list(TUNING_KINDS) if has_front else ["convergence"]
    builders = {"convergence": lambda: tuning_figure(record), "pareto": lambda: tuning_pareto_figure(record)}
    return {kind: builders[kind]() for kind in check_kinds(kinds, TUNING_KINDS)}


def windowed(figure: Figure, kind: str, window: TimeWindow) -> Figure:
    """The figure's title says the window; time axes show exactly it (the samples are already cut to it)."""
    if window.whole:
        return figure
    layout: dict[str, Any] = dict(figure["layout"])
    layout["title"] = {**layout["title"], "text": f"{layout['title']['text']}, {window.describe()}"}
    if kind in TIME_KINDS:
        ts = [t for trace in figure["data"] for t in (trace["x"][:1] + trace["x"][-1:]) if t is not None]
        if ts:
            start = window.start if window.start is not None else min(ts)
            end = window.end if window.end is not None else max(ts)
            layout["xaxis"] = {**layout["xaxis"], "range": [start, end]}
    return {"data": figure["data"], "layout": layout}
