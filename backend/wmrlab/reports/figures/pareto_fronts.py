"""Pareto fronts of NSGA-II tunings: the tuned objective (log axis) against the second objective (control
energy or peak torque), a stepped line of non-dominated gain sets per front, each point's gains in its hover
text.
`pareto_figure` with no fronts is the template a page fills with fronts it holds (a benchmark's)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from wmrlab.reports.figures.campaign_look import metric_title
from wmrlab.reports.figures.style import axis, base_layout, controller_colour, controller_label, plotly_text

OBJECTIVE_TITLES = {"itae": "ITAE", "iae": "IAE", "ise": "ISE", "rms_epose": "RMS e_pose"}


@dataclass(frozen=True)
class ParetoFront:
    """One front: its legend label, its controller (for the colour) and its points {gains, <objective>,
    <against>}."""

    label: str
    controller: str
    points: Sequence[Mapping[str, Any]] = field(default_factory=tuple)


def front_trace(front: ParetoFront, objective: str, against: str) -> dict[str, Any]:
    points = list(front.points)
    return {
        "type": "scatter", "mode": "lines+markers", "name": plotly_text(front.label),
        "line": {"color": controller_colour(front.controller), "shape": "hv"}, "marker": {"size": 6},
        "x": [p.get(objective) for p in points], "y": [p.get(against) for p in points],
        "text": ["<br>".join(f"{plotly_text(k)} {v:.4g}" for k, v in (p.get("gains") or {}).items())
                 for p in points],
        "hovertemplate": "%{x:.4g}, %{y:.4g}<br>%{text}<extra>%{fullData.name}</extra>"}


def pareto_figure(fronts: Sequence[ParetoFront], objective: str = "itae", against: str = "control_energy",
                  title: str | None = None) -> dict[str, Any]:
    """The fronts on one figure; `title` defaults to `ITAE against control energy`."""
    name = OBJECTIVE_TITLES.get(objective, objective.upper())
    text = title if title is not None else f"{name} against {against.replace('_', ' ')}"
    return {"data": [front_trace(f, objective, against) for f in fronts], "layout": base_layout(
        hovermode="closest", title={"text": plotly_text(text), "x": 0, "font": {"size": 13}},
        xaxis=axis(name, type="log"), yaxis=axis(metric_title(against)))}


def tuning_fronts(controller: str, spec: Mapping[str, Any], result: Mapping[str, Any] | None
                  ) -> tuple[list[ParetoFront], str, str]:
    """A tuning's front (none unless it ran NSGA-II), its objective and its second objective."""
    objective = str(spec.get("objective", "itae"))
    against = str((spec.get("optimizer") or {}).get("against", "control_energy"))
    points = (result or {}).get("front") or []
    fronts = [ParetoFront(controller_label(controller), controller, points)] if points else []
    return fronts, objective, against
