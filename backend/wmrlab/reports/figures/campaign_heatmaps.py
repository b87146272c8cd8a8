"""A campaign's statistic over its first two grid axes: a heat map per controller, each on its own colour
scale (so that every controller's own variation shows) or all on one (`shared`, to compare their levels)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from wmrlab.reports.figures.campaign_look import (FIGURE_MARGIN, SlotStyle, heading, metric_title,
                                                  metric_unit, quantity_title)
from wmrlab.reports.figures.style import axis, base_layout


def _span(values: Sequence[float | None]) -> list[float | None]:
    finite = [v for v in values if v is not None]
    return [min(finite), max(finite)] if finite else [None, None]


def heatmap_figure(summary: Mapping[str, Any], styles: Sequence[SlotStyle], *, statistic: str = "mean",
                   shared: bool = False) -> dict[str, Any]:
    """One heat map of `statistic` per controller slot, side by side, rows the first grid axis."""
    rows, cols = summary["grid"]["values"][:2]
    names, quantities, metric = summary["grid"]["names"], summary.get("quantities"), summary["metric"]
    n = len(summary["points"])
    every = _span([v for points in summary["points"] for v in points[statistic]])
    gap = 0.04 if shared else 0.08
    width = (1 - gap * (n - 1) - (0.05 if shared else 0.03)) / n
    scale_text = " (one colour scale)" if shared else " (a colour scale per controller)"
    title = f"{statistic} {metric_title(metric)} over {names[0]} × {names[1]}{scale_text}"
    layout = base_layout(title=heading(title), hovermode="closest", margin=dict(FIGURE_MARGIN),
                         annotations=[])
    traces = []
    for slot, points in enumerate(summary["points"]):
        style, suffix, left = styles[slot], "" if slot == 0 else str(slot + 1), slot * (width + gap)
        zmin, zmax = every if shared else _span(points[statistic])
        layout[f"xaxis{suffix}"] = axis(quantity_title(names[1], quantities), domain=[left, left + width],
                                        anchor=f"y{suffix}", type="category")
        layout[f"yaxis{suffix}"] = axis(quantity_title(names[0], quantities) if slot == 0 else "",
                                        anchor=f"x{suffix}", type="category", showticklabels=slot == 0)
        layout["annotations"].append({
            "text": style.label, "xref": "paper", "yref": "paper", "x": left + width / 2, "y": 1.0,
            "xanchor": "center", "yanchor": "bottom", "showarrow": False, "font": {"color": style.colour}})
        values = points[statistic]
        traces.append({
            "type": "heatmap", "name": style.label, "x": [f"{c:g}" for c in cols],
            "y": [f"{r:g}" for r in rows],
            "z": [values[i * len(cols):(i + 1) * len(cols)] for i in range(len(rows))], "zmin": zmin,
            "zmax": zmax, "xaxis": f"x{suffix}", "yaxis": f"y{suffix}", "colorscale": "Viridis",
            "showscale": not shared or slot == n - 1,
            "colorbar": {"title": {"text": metric_unit(metric)}, "x": 1.0 if shared else left + width + 0.005,
                         "xanchor": "left", "thickness": 10, "len": 0.85, "tickformat": ".3~g"},
            "hovertemplate": f"{style.label}<br>{names[0]} %{{y}}<br>{names[1]} %{{x}}<br>{statistic} "
                             "%{z:.4g}<extra></extra>"})
    return {"data": traces, "layout": layout}
