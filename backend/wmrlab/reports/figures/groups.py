"""Group mean ± band: the time figures of many runs drawn as one line per group of runs — the mean of the
group's runs at every instant — inside a band of ± one sample standard deviation, instead of one line per run.

A group holds the runs of one controller (its colour) that share a time axis: `by="controller"` groups a
controller's runs on one reference and horizon (e.g. the eight initial poses of Tables 5.3–5.8 in one band),
`by="scenario"` a controller's runs on one whole scenario (repeats, tuned and thesis gains). The statistics are
taken on the full stored series (each run interpolated onto its group's first run's time stamps, the same ones
when their dt agrees), then sampled for plotting as the runs are (every bucket's extrema of mean and band kept).
"""

from __future__ import annotations

import json
import warnings
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from wmrlab.errors import SpecError
from wmrlab.reports.figures import compare
from wmrlab.reports.figures.compare import Figure, Panel, stacked, values
from wmrlab.reports.figures.downsample import minmax_indices
from wmrlab.reports.figures.runs import FigureRun, scenario_key
from wmrlab.reports.figures.style import DASHES, controller_colour, controller_label

GROUPINGS = ("controller", "scenario")
GROUPED_KINDS = ("errors", "velocities", "torques", "machine")


def check_grouping(by: str) -> str:
    if by not in GROUPINGS:
        raise SpecError("group", by, f"allowed: {', '.join(GROUPINGS)}")
    return by


def _reference_key(run: FigureRun) -> str:
    return json.dumps({"trajectory": run.scenario.get("trajectory"), "duration": run.scenario.get("duration")},
                      sort_keys=True, default=str)


def _reference_text(run: FigureRun) -> str:
    kind = (run.scenario.get("trajectory") or {}).get("type", "?")
    duration = run.scenario.get("duration")
    return f"{kind}, {duration:g} s" if isinstance(duration, (int, float)) else str(kind)


@dataclass(frozen=True)
class RunGroup:
    """`mean` carries the group's look and label with its mean series; `spread` the standard deviation of each
    channel on the same samples; `members` the runs, sampled on those samples too (for limits, disturbances)."""

    key: str
    mean: FigureRun
    spread: dict[str, np.ndarray]
    members: tuple[FigureRun, ...]


def group_runs(runs: Sequence[FigureRun], by: str = "controller", max_points: int = 3000) -> list[RunGroup]:
    """The groups of full-resolution `runs`, in the order their first run appears."""
    check_grouping(by)
    keyed: dict[tuple[str, str], list[FigureRun]] = {}
    for run in runs:
        keyed.setdefault((run.controller, _reference_key(run) if by == "controller" else scenario_key(run)),
                         []).append(run)
    conditions = list(dict.fromkeys(condition for _, condition in keyed))  # the dash: one per condition
    controllers = [controller for controller, _ in keyed]
    groups = []
    for (controller, condition), members in keyed.items():
        qualifier = ""
        if controllers.count(controller) > 1:  # say which of the controller's groups this is
            qualifier = f", {_reference_text(members[0])}" if by == "controller" else f", scenario of #{members[0].id}"
        groups.append(_group(f"{controller}|{condition}", members, conditions.index(condition), qualifier,
                             max_points))
    return groups


def _group(key: str, members: list[FigureRun], index: int, qualifier: str, max_points: int) -> RunGroup:
    first = members[0]
    t = np.asarray(first.series["t"], dtype=float)
    channels = [c for c in first.series if c != "t" and all(c in m.series for m in members)]
    # Every member on the first member's time stamps (an identity when their dt and window agree).
    stack = {c: np.vstack([_on_grid(t, m, c) for m in members]) for c in channels}
    with warnings.catch_warnings():  # an instant where every member is non-finite stays a gap
        warnings.simplefilter("ignore", RuntimeWarning)
        mean = {c: np.nanmean(v, axis=0) for c, v in stack.items()}
        spread = {c: np.nanstd(v, axis=0, ddof=1) if len(members) > 1 else np.zeros_like(t)
                  for c, v in stack.items()}
    # Sampled for plotting so that the band's edges keep their extrema.
    edges = [mean[c] + sign * spread[c] for c in channels for sign in (-1, 1)]
    rows = minmax_indices(np.nan_to_num(np.column_stack(edges or [t])), max_points) if t.size else np.arange(0)
    runs = f"{len(members)} run{'s' if len(members) > 1 else ''}"
    look = {"label": f"{controller_label(first.controller)}{qualifier}: mean ± σ of {runs}",
            "colour": controller_colour(first.controller), "dash": DASHES[index % len(DASHES)]}

    def sampled(run: FigureRun, series: dict[str, np.ndarray]) -> FigureRun:
        return FigureRun(id=run.id, controller=run.controller, scenario=run.scenario, gains=run.gains,
                         series={"t": t[rows], **{c: series[c][rows] for c in channels}}, **look)

    members_sampled = tuple(sampled(m, {c: stack[c][i] for c in channels}) for i, m in enumerate(members))
    return RunGroup(key=key, mean=sampled(first, mean), spread={c: spread[c][rows] for c in channels},
                    members=members_sampled)


def _on_grid(t: np.ndarray, run: FigureRun, channel: str) -> np.ndarray:
    own_t = np.asarray(run.series["t"], dtype=float)
    y = np.asarray(run.series[channel], dtype=float)
    if own_t.shape == t.shape and np.array_equal(own_t, t):
        return y
    inside = (t >= own_t[0]) & (t <= own_t[-1]) if own_t.size else np.zeros(t.shape, dtype=bool)
    out = np.full(t.shape, np.nan)
    out[inside] = np.interp(t[inside], own_t, y)
    return out


def _rgba(hex_colour: str, alpha: float) -> str:
    n = int(hex_colour.lstrip("#"), 16)
    return f"rgba({(n >> 16) & 255}, {(n >> 8) & 255}, {n & 255}, {alpha})"


def _bands(groups: Sequence[RunGroup], panels: Sequence[Panel]) -> list[tuple[int, dict[str, Any]]]:
    """Per panel and group: the lower edge, then the upper edge filled down to it (mean ± σ)."""
    out = []
    for p, panel in enumerate(panels):
        for group in groups:
            run = group.mean
            for series in panel.series:
                if series.role != "run" or series.value not in group.spread:
                    continue
                t, mean, sigma = run.series["t"], run.series[series.value], group.spread[series.value]
                edge = {"type": "scatter", "mode": "lines", "name": f"{run.label} ± σ", "x": values(t),
                        "line": {"width": 0, "color": run.colour}, "legendgroup": f"run{run.id}",
                        "showlegend": False, "hoverinfo": "skip",
                        "meta": {"role": "band", "run": run.id, "panel": panel.title,
                                 "members": [m.id for m in group.members]}}
                out.append((p, {**edge, "y": values(mean - sigma)}))
                out.append((p, {**edge, "y": values(mean + sigma), "fill": "tonexty",
                                "fillcolor": _rgba(run.colour, 0.18)}))
    return out


def grouped_figure(kind: str, groups: Sequence[RunGroup]) -> Figure:
    """The figure `kind` (one of GROUPED_KINDS) with one mean line and band per group."""
    if kind == "machine":
        groups = [g for g in groups if compare.has_dc_motors(g.mean)]
    means = [g.mean for g in groups]
    members = [m for g in groups for m in g.members]
    panels, heading, extra = {
        "errors": (compare.ERROR_PANELS, compare.ERROR_HEADING, []),
        "velocities": (compare.VELOCITY_PANELS, compare.VELOCITY_HEADING, []),
        "torques": (compare.TORQUE_PANELS, None, compare.torque_extras(members)),
        "machine": (compare.MACHINE_PANELS, compare.MACHINE_HEADING, []),
    }[kind]
    heading = heading or compare.torque_heading(extra)
    return stacked(means, panels, f"{heading}: group mean ± 1σ", _bands(groups, panels) + list(extra))
