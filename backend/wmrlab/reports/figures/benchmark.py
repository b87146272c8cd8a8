"""A benchmark's figures, from its report (`wmrlab.benchmark.benchmark_report`): the anytime curves — the median
best-so-far objective over seeds against simulations spent, with its 25–75 % band, one line per optimizer, for
one controller on one scenario — and the optimizers' mean ranks over the problems.

The report comes as plain JSON values; optimizer labels are the caller's (the benchmark package names them).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from wmrlab.reports.figures.style import axis, base_layout, controller_label, plotly_text, title

OPTIMIZER_COLOURS = {"ga": "#0072B2", "de": "#D55E00", "cmaes": "#009E73", "tpe": "#CC79A7", "random": "#777777"}
OTHER_COLOUR = "#333333"
_EDGE = {"color": "rgba(0,0,0,0)", "width": 0, "shape": "hv"}


def _objective_title(objective: str) -> str:
    return objective.upper() if objective.isalpha() else objective


def anytime_figure(curves: Sequence[Mapping[str, Any]], controller: str, scenario: str, objective: str,
                   optimizer_labels: Mapping[str, str]) -> dict[str, Any]:
    """Per optimizer of `curves` (the report's `anytime` entries of `controller` on `scenario`): the lower and
    upper quartile as an invisible band's edges, then the median, each set in one legend group."""
    data = []
    for curve in curves:
        optimizer = curve["optimizer"]
        colour = OPTIMIZER_COLOURS.get(optimizer, OTHER_COLOUR)
        common = {"type": "scatter", "mode": "lines", "x": list(curve["simulations"]), "legendgroup": optimizer}
        data += [
            {**common, "y": list(curve["q25"]), "line": _EDGE, "showlegend": False, "hoverinfo": "skip",
             "meta": {"role": "q25", "optimizer": optimizer}},
            {**common, "y": list(curve["q75"]), "line": _EDGE, "fill": "tonexty", "fillcolor": f"{colour}33",
             "showlegend": False, "hoverinfo": "skip", "meta": {"role": "q75", "optimizer": optimizer}},
            {**common, "y": list(curve["median"]), "name": plotly_text(optimizer_labels.get(optimizer, optimizer)),
             "line": {"color": colour, "width": 2, "shape": "hv"}, "meta": {"role": "median", "optimizer": optimizer}},
        ]
    name = _objective_title(objective)
    layout = base_layout(
        title={**title(plotly_text(f"{controller_label(controller)} on {scenario}: median best-so-far over seeds")),
               "font": {"size": 13}},
        xaxis=axis("simulations"), yaxis=axis(f"best {name} so far", type="log"))
    return {"data": data, "layout": layout}


def ranks_figure(optimizer_tests: Mapping[str, Any] | None, optimizer_labels: Mapping[str, str]) -> dict[str, Any]:
    """The optimizers' mean ranks over the problems (1: best on every problem), best first, as bars."""
    ranks = (optimizer_tests or {}).get("mean_ranks") or {}
    ordered = sorted(ranks, key=ranks.get)
    data = [{"type": "bar", "orientation": "h", "y": [plotly_text(optimizer_labels.get(o, o)) for o in ordered],
             "x": [ranks[o] for o in ordered], "marker": {"color": [OPTIMIZER_COLOURS.get(o, OTHER_COLOUR)
                                                                   for o in ordered]},
             "hovertemplate": "%{y}: mean rank %{x:.2f}<extra></extra>", "meta": {"optimizers": ordered}}]
    blocks = (optimizer_tests or {}).get("blocks", 0)
    layout = base_layout(title=title(f"Optimizers' mean rank over {blocks} problems (lower is better)"),
                         xaxis=axis("mean rank", rangemode="tozero"), yaxis=axis("", autorange="reversed"),
                         hovermode="closest", showlegend=False, height=80 + 28 * max(1, len(ordered)))
    return {"data": data, "layout": layout}
