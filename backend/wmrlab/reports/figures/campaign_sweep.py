"""A campaign's metric against its one swept quantity: per controller the median line (or the band's
statistic) with the 25–75 % and 5–95 % ranges of the draws, and with a band its limit and where each
controller leaves it."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from wmrlab.reports.figures.campaign_look import (FIGURE_MARGIN, STAT_NAMES, SlotStyle, heading, metric_label,
                                                  metric_title, quantity_title, rgba)
from wmrlab.reports.figures.style import axis, base_layout

_EDGE = {"color": "rgba(0,0,0,0)", "width": 0}


def _scaled(values: Sequence[float | None], scale: float) -> list[float | None]:
    return [None if v is None else v * scale for v in values]


def _range(x: list, low: list, high: list, group: str, fill: str) -> list[dict[str, Any]]:
    """Two invisible lines, the upper filled down to the lower."""
    common = {"type": "scatter", "mode": "lines", "x": x, "line": _EDGE, "legendgroup": group,
              "showlegend": False, "hoverinfo": "skip"}
    return [{**common, "y": low}, {**common, "y": high, "fill": "tonexty", "fillcolor": fill}]


def _band_traces(band: Mapping[str, Any], slot: int, x: list, style: SlotStyle, scale: float,
                 group: str) -> list[dict[str, Any]]:
    entry = band["controllers"][slot]
    limit = None if entry["limits"][1] is None else entry["limits"][1] * scale
    common = {"type": "scatter", "legendgroup": group, "showlegend": False}
    traces = [{**common, "mode": "lines", "x": [x[0], x[-1]], "y": [limit, limit],
               "line": {"color": style.colour, "width": 1, "dash": "dot"},
               "hovertemplate": f"{style.label}: band limit %{{y:.4g}}<extra></extra>"}]
    if entry["leaves_at"] is not None:
        value = entry["values"][x.index(entry["leaves_at"])]
        traces.append({**common, "mode": "markers", "x": [entry["leaves_at"]],
                       "y": [None if value is None else value * scale],
                       "marker": {"symbol": "x-thin-open", "size": 14,
                                  "line": {"width": 2, "color": style.colour}},
                       "hovertemplate": f"{style.label} leaves the band at %{{x}}<extra></extra>"})
    return traces


def _centre_line(points: Mapping[str, Any], x: list, style: SlotStyle, centre: str, scale: float,
                 group: str) -> dict[str, Any]:
    """The band's statistic (the median without a band), its 5–95 % range and divergence in the hover."""
    low, high = _scaled(points["p5"], scale), _scaled(points["p95"], scale)
    name = STAT_NAMES.get(centre, centre)
    return {
        "type": "scatter", "mode": "lines+markers", "name": style.label, "x": x,
        "y": _scaled(points[centre], scale), "legendgroup": group,
        "line": {"color": style.colour, "width": 2, "dash": style.dash}, "marker": {"size": 5},
        "customdata": [[lo, hi, None if d is None else 100 * d]
                       for lo, hi, d in zip(low, high, points["diverged"])],
        "hovertemplate": f"{style.label}: {name} %{{y:.4g}} (5–95 %: %{{customdata[0]:.4g}} … "
                         "%{customdata[1]:.4g}; diverged %{customdata[2]:.0f} %)<extra></extra>"}


def sweep_figure(summary: Mapping[str, Any], styles: Sequence[SlotStyle], *, relative: bool = False,
                 log: bool = False) -> dict[str, Any]:
    """The sweep of `summary` (one grid axis); `relative` divides each controller's values by its line's value
    at the first swept point, `log` draws the swept quantity on a log axis."""
    x = list(summary["grid"]["values"][0])
    name = summary["grid"]["names"][0]
    metric = summary["metric"]
    band = summary.get("band") if (summary.get("band") or {}).get("metric") == metric else None
    centre = band["statistic"] if band else "p50"
    traces: list[dict[str, Any]] = []
    for slot, points in enumerate(summary["points"]):
        style, group = styles[slot], f"slot{slot}"
        first = points[centre][0]
        scale = 1 / first if relative and first else 1
        for (lo, hi), alpha in ((("p5", "p95"), 0.12), (("p25", "p75"), 0.25)):
            traces += _range(x, _scaled(points[lo], scale), _scaled(points[hi], scale), group,
                             rgba(style.colour, alpha))
        traces.append(_centre_line(points, x, style, centre, scale, group))
        if band:
            traces += _band_traces(band, slot, x, style, scale, group)
    relative_text = ", relative to the first swept value," if relative else ""
    title = (f"{metric_title(metric)}{relative_text} against {name}: {STAT_NAMES.get(centre, centre)}, "
             "25–75 % and 5–95 % of the draws")
    y_title = f"{metric_label(metric)} / value at {x[0]:g}" if relative else metric_title(metric)
    return {"data": traces, "layout": base_layout(
        title=heading(title), hovermode="x unified", margin=dict(FIGURE_MARGIN),
        xaxis=axis(quantity_title(name, summary.get("quantities")), **({"type": "log"} if log else {})),
        yaxis=axis(y_title))}
