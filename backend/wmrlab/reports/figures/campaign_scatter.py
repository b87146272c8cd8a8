"""A Monte Carlo campaign's metric against each drawn parameter: one small panel per parameter, a point per
sample and controller (its colour), from the stored sample rows; diverged samples are left out, as in the
statistics."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

from wmrlab.reports.figures.campaign_look import SlotStyle, heading, metric_title, quantity_title
from wmrlab.reports.figures.style import axis, base_layout

SCATTER_LIMIT = 5000  # sample rows drawn (a campaign's first ones when it has more; SVG points stay quick)
PER_ROW = 3
GAP_X, GAP_Y = 0.07, 0.16


def drawn_quantities(summary: Mapping[str, Any]) -> list[str]:
    """The drawn (random, not grid) quantities of a summary."""
    return [q["name"] for q in summary.get("quantities") or () if not q.get("grid")]


def _kept(rows: Sequence[Mapping[str, Any]], slot: int, metric: str) -> list[Mapping[str, Any]]:
    """The rows whose slot converged with a finite value of the metric."""
    def finite(m: Mapping[str, Any] | None) -> bool:
        value = (m or {}).get(metric)
        number = isinstance(value, int | float) and math.isfinite(value)
        return m is not None and not m.get("diverged") and number
    return [r for r in rows if slot < len(r["metrics"]) and finite(r["metrics"][slot])]


def scatter_figure(summary: Mapping[str, Any], rows: Sequence[Mapping[str, Any]],
                   styles: Sequence[SlotStyle]) -> dict[str, Any]:
    """`rows` are sample rows {sample, parameters, metrics (one per slot)}, at most SCATTER_LIMIT of them."""
    names, metric, quantities = drawn_quantities(summary), summary["metric"], summary.get("quantities")
    cols = max(1, min(PER_ROW, len(names)))
    nrows = max(1, math.ceil(len(names) / cols))
    width, height = (1 - GAP_X * (cols - 1)) / cols, (1 - GAP_Y * (nrows - 1)) / nrows
    title = f"{metric_title(metric)} against each drawn parameter ({len(rows)} samples, diverged left out)"
    layout = base_layout(
        title=heading(title), hovermode="closest", margin={"l": 70, "r": 16, "t": 70, "b": 48},
        height=120 + 260 * nrows)
    kept = [_kept(rows, slot, metric) for slot in range(len(styles))]
    traces = []
    for p, name in enumerate(names):
        suffix, col, row = "" if p == 0 else str(p + 1), p % cols, p // cols
        left, top = col * (width + GAP_X), 1 - row * (height + GAP_Y)
        layout[f"xaxis{suffix}"] = axis(quantity_title(name, quantities), domain=[left, left + width],
                                        anchor=f"y{suffix}")
        layout[f"yaxis{suffix}"] = axis(metric_title(metric) if col == 0 else "", domain=[top - height, top],
                                        anchor=f"x{suffix}")
        for slot, style in enumerate(styles):
            drawn = kept[slot]
            traces.append({
                "type": "scatter", "mode": "markers", "name": style.label, "legendgroup": f"slot{slot}",
                "showlegend": p == 0, "x": [r["parameters"][name] for r in drawn],
                "y": [r["metrics"][slot][metric] for r in drawn], "customdata": [r["sample"] for r in drawn],
                "xaxis": f"x{suffix}", "yaxis": f"y{suffix}",
                "marker": {"color": style.colour, "size": 5, "opacity": 0.7},
                "meta": {"parameter": name, "slot": slot},
                "hovertemplate": f"{style.label}: sample %{{customdata}}<br>{name} %{{x:.4g}}<br>"
                                 f"{metric} %{{y:.4g}}<extra></extra>"})
    return {"data": traces, "layout": layout}
