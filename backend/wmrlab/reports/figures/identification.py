"""An identification's residual plot: the identified robot simulated under the log's torques minus the logged
v and ω, over time, the held-out end of the log marked (the fit's part before it, the prediction after)."""

from __future__ import annotations

from typing import Any

import numpy as np

from wmrlab.reports.figures.compare import values
from wmrlab.reports.figures.downsample import minmax_indices
from wmrlab.reports.figures.style import BOTTOM_LEGEND, LIMIT_COLOUR, axis, base_layout, plotly_text, title

MAX_POINTS = 2000
CHANNELS = (("v", "v residual [m/s]", "#0072B2"), ("omega", "ω residual [rad/s]", "#D55E00"))


def residual_figure(t: np.ndarray, residuals: dict[str, np.ndarray], heldout_from: float | None,
                    source: str = "") -> dict[str, Any]:
    """The Plotly figure dict of the residuals (the module's docstring).

    Parameters
    ----------
    t : numpy.ndarray
        The log's time base [s].
    residuals : dict of str to numpy.ndarray
        "v" and "omega": simulated − logged on `t`, NaN where the log is not valid.
    heldout_from : float or None
        Where the held-out end of the log starts [s], marked by a line; None for no mark.
    source : str
        The log's name, for the title.
    """
    t = np.asarray(t, dtype=float)
    columns = np.column_stack([np.asarray(residuals[name], dtype=float) for name, _, _ in CHANNELS])
    keep = minmax_indices(np.nan_to_num(columns), MAX_POINTS)
    data = [{"type": "scatter", "mode": "lines", "name": label, "x": t[keep].tolist(),
             "y": values(columns[keep, i]), "yaxis": "y" if i == 0 else "y2",
             "line": {"color": colour, "width": 1.2}, "meta": {"channel": name}}
            for i, (name, label, colour) in enumerate(CHANNELS)]
    shapes = []
    if heldout_from is not None:
        shapes = [{"type": "line", "xref": "x", "yref": "paper", "x0": heldout_from, "x1": heldout_from,
                   "y0": 0, "y1": 1, "line": {"color": LIMIT_COLOUR, "dash": "dash", "width": 1}}]
    named = f": {plotly_text(source)}" if source else ""
    layout = base_layout(
        title=title(f"Identified model − log{named} (fit, then held-out from the dashed line)"),
        xaxis=axis("t [s]", anchor="y2"), yaxis=axis("v [m/s]", domain=[0.55, 1.0]),
        yaxis2=axis("ω [rad/s]", domain=[0.0, 0.45]), shapes=shapes, legend=dict(BOTTOM_LEGEND),
        margin={"l": 70, "r": 16, "t": 48, "b": 64})
    return {"data": data, "layout": layout}
