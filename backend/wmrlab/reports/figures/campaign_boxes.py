"""A campaign's metric per controller over all its samples: a box from the percentiles (box 25–75 %, median,
whiskers 5–95 %), the mean ± σ, and the worst converged sample marked ◇."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from wmrlab.reports.figures.campaign_look import FIGURE_MARGIN, SlotStyle, heading, metric_title, rgba
from wmrlab.reports.figures.style import BOTTOM_LEGEND, axis, base_layout


def box_figure(summary: Mapping[str, Any], styles: Sequence[SlotStyle]) -> dict[str, Any]:
    metric = summary["metric"]
    traces: list[dict[str, Any]] = []
    for slot, entry in enumerate(summary["controllers"]):
        stats = entry["statistics"].get(metric)
        if not stats:
            continue
        style = styles[slot]
        traces.append({
            "type": "box", "name": style.label, "x": [style.label], "q1": [stats["p25"]],
            "median": [stats["p50"]], "q3": [stats["p75"]], "lowerfence": [stats["p5"]],
            "upperfence": [stats["p95"]], "mean": [stats["mean"]], "sd": [stats["std"]], "boxmean": "sd",
            "marker": {"color": style.colour}, "line": {"color": style.colour},
            "fillcolor": rgba(style.colour, 0.2), "showlegend": False})
        worst = next((w for w in entry.get("worst") or () if not w["diverged"]), None)
        if worst:
            hover = f"{style.label}: worst converged sample {worst['sample']}, %{{y:.4g}}<extra></extra>"
            traces.append({"type": "scatter", "mode": "markers", "name": f"{style.label} worst",
                           "x": [style.label], "y": [worst["value"]], "showlegend": False,
                           "marker": {"symbol": "diamond-open", "size": 10, "color": style.colour},
                           "hovertemplate": hover})
    samples = summary["samples"]
    title = f"{metric_title(metric)} per controller over {samples} samples (whiskers 5–95 %, ◇ worst)"
    return {"data": traces, "layout": base_layout(
        title=heading(title), hovermode="closest", legend=dict(BOTTOM_LEGEND),
        yaxis=axis(metric_title(metric)), xaxis=axis(""), margin=dict(FIGURE_MARGIN))}
