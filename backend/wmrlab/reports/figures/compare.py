"""The compare view's figures, after the thesis's Figures 5.x: x–y paths over the reference, pose errors,
velocities against their commands, wheel torques with the disturbance — one trace per run in each panel.

Each builder takes styled `FigureRun`s and returns a Plotly figure dict `{"data": [...], "layout": {...}}`;
every trace carries `meta` (role: run | command | reference | disturbance, run id, panel) so that the page and
its tests can tell the traces apart.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from wmrlab.reports.figures.runs import FigureRun
from wmrlab.core.limits import TorqueLimit, actuator_torque_limit
from wmrlab.reports.figures.style import BOTTOM_LEGEND, LIMIT_COLOUR, REFERENCE_COLOUR, axis, base_layout, title

Figure = dict[str, Any]

# e_pose = √(e_x² + e_y²) and τ_d = A·sin(f t) are derived from the stored channels.
CHANNELS = ("x", "y", "x_r", "y_r", "e_x", "e_y", "e_theta", "e_pose", "v", "omega", "v_c", "omega_c",
            "tau_r", "tau_l", "tau_d")
# Runs with the realism layers (sampled control, sensors, DC motors) also store these.
MACHINE_CHANNELS = ("i_r", "i_l", "u_r", "u_l", "v_m", "omega_m", "tau_c_r", "tau_c_l")


def values(array: np.ndarray) -> list:
    """A series as JSON numbers, non-finite samples as null (a gap in the line)."""
    array = np.asarray(array, dtype=float)
    if np.isfinite(array).all():
        return array.tolist()
    return [v if np.isfinite(v) else None for v in array.tolist()]


def _line(run: FigureRun, **extra: Any) -> dict[str, Any]:
    return {"color": run.colour, "dash": run.dash, "width": 1.6, **extra}


def _same_reference(a: FigureRun, b: FigureRun) -> bool:
    return (a.scenario.get("trajectory") == b.scenario.get("trajectory")
            and a.scenario.get("duration") == b.scenario.get("duration"))


def path_figure(runs: Sequence[FigureRun]) -> Figure:
    """The x–y path of each run over the reference x_r, y_r (one reference per distinct trajectory)."""
    paths, references, drawn = [], [], []
    for run in runs:
        if not any(_same_reference(other, run) for other in drawn):
            drawn.append(run)
            references.append({
                "type": "scatter", "mode": "lines", "name": "reference" if not references else f"reference (#{run.id})",
                "x": values(run.series["x_r"]), "y": values(run.series["y_r"]),
                "line": {"color": REFERENCE_COLOUR, "dash": "dash", "width": 2},
                "meta": {"role": "reference"}, "hoverinfo": "skip",
            })
        paths.append({
            "type": "scatter", "mode": "lines", "name": run.label, "x": values(run.series["x"]),
            "y": values(run.series["y"]), "line": _line(run), "meta": {"role": "run", "run": run.id},
            "hovertemplate": f"{run.label}<br>x %{{x:.3f}} m<br>y %{{y:.3f}} m<extra></extra>",
        })
    # One "start" per distinct start point (to 1 cm), so that runs from one pose do not pile their labels up.
    starts: dict[tuple[float, float], FigureRun] = {}
    for run in runs:
        if len(run.series["x"]):
            starts.setdefault((round(float(run.series["x"][0]), 2), round(float(run.series["y"][0]), 2)), run)
    shared = len(starts) < len([r for r in runs if len(r.series["x"])])
    annotations = [{
        "x": float(run.series["x"][0]), "y": float(run.series["y"][0]), "text": "start", "showarrow": True,
        "arrowhead": 2, "ax": 24, "ay": -20, "font": {"size": 10, "color": "#444" if shared else run.colour},
        "arrowcolor": "#444" if shared else run.colour,
    } for run in starts.values()]
    layout = base_layout(title=title("Path x–y over the reference"), hovermode="closest", xaxis=axis("x [m]"),
                         yaxis=axis("y [m]", scaleanchor="x", scaleratio=1), annotations=annotations,
                         legend=BOTTOM_LEGEND, margin={"l": 60, "r": 16, "t": 44, "b": 80})
    return {"data": paths + references, "layout": layout}


@dataclass(frozen=True)
class Series:
    """One line per run in a panel: a channel (or a function of the run's series) with its look."""

    value: str | Callable[[FigureRun], np.ndarray | None]
    suffix: str = ""
    line: dict[str, Any] = field(default_factory=dict)
    opacity: float = 1.0
    role: str = "run"


@dataclass(frozen=True)
class Panel:
    title: str
    series: tuple[Series, ...]


def stacked(runs: Sequence[FigureRun], panels: Sequence[Panel], heading: str,
            extra: Sequence[tuple[int, dict[str, Any]]] = ()) -> Figure:
    """Panels stacked on one shared time axis; `extra` adds (panel index, trace) pairs after the runs."""
    n = len(panels)
    gap = 0.06
    height = (1 - gap * (n - 1)) / n
    # The legend sits under the time axis so that a long one never covers the title.
    layout = base_layout(title=title(heading), margin={"l": 80, "r": 16, "t": 44, "b": 92}, legend=BOTTOM_LEGEND)
    traces = []
    for p, panel in enumerate(panels):
        suffix = "" if p == 0 else str(p + 1)
        top = 1 - p * (height + gap)
        layout[f"yaxis{suffix}"] = axis(panel.title, domain=[max(round(top - height, 9), 0.0), round(top, 9)])
        layout[f"xaxis{suffix}"] = axis("t [s]" if p == n - 1 else "", anchor=f"y{suffix}",
                                        showticklabels=p == n - 1, **({} if p == 0 else {"matches": "x"}))
        for run in runs:
            for series in panel.series:
                y = series.value(run) if callable(series.value) else run.series.get(series.value)
                if y is None:
                    continue
                traces.append({
                    "type": "scatter", "mode": "lines", "x": values(run.series["t"]), "y": values(y),
                    "xaxis": f"x{suffix}", "yaxis": f"y{suffix}",
                    # A command (v_c, ω_c) shares its run's legend entry: one click hides the run with its command.
                    "name": f"{run.label} {series.suffix}" if series.suffix else run.label,
                    "legendgroup": f"run{run.id}", "showlegend": p == 0 and not series.suffix,
                    "line": _line(run, **series.line), "opacity": series.opacity,
                    "meta": {"role": series.role, "run": run.id, "panel": panel.title},
                })
        for index, trace in extra:
            if index == p:
                traces.append({**trace, "xaxis": f"x{suffix}", "yaxis": f"y{suffix}"})
    return {"data": traces, "layout": layout}


ERROR_PANELS = (
    Panel("e_x [m]", (Series("e_x"),)),
    Panel("e_y [m]", (Series("e_y"),)),
    Panel("e_θ [rad]", (Series("e_theta"),)),
    Panel("e_pose [m]", (Series("e_pose"),)),
)
ERROR_HEADING = "Pose errors against time (eq. 4.24)"
_COMMAND = {"dash": "dot", "width": 1.2}
VELOCITY_PANELS = (
    Panel("v [m/s]", (Series("v"), Series("v_c", "v_c", _COMMAND, 0.8, "command"))),
    Panel("ω [rad/s]", (Series("omega"), Series("omega_c", "ω_c", _COMMAND, 0.8, "command"))),
)
VELOCITY_HEADING = "Velocities v, ω (solid) against their commands v_c, ω_c (dotted)"


def error_figure(runs: Sequence[FigureRun]) -> Figure:
    return stacked(runs, ERROR_PANELS, ERROR_HEADING)


def velocity_figure(runs: Sequence[FigureRun]) -> Figure:
    return stacked(runs, VELOCITY_PANELS, VELOCITY_HEADING)


def _disturbance_traces(runs: Sequence[FigureRun]) -> list[tuple[int, dict[str, Any]]]:
    """τ_d = A·sin(f t) of each distinct disturbance of the runs (section 5.2.3), in both torque panels."""
    seen: dict[tuple, FigureRun] = {}
    for run in runs:
        d = run.scenario.get("disturbance") or {}
        if d.get("amplitude") and "tau_d" in run.series:
            seen.setdefault((d["amplitude"], d.get("frequency")), run)
    traces = []
    for (amplitude, frequency), run in seen.items():
        label = f"τ_d = {amplitude:g}·sin({frequency:g} t)"
        for panel in (0, 1):
            traces.append((panel, {
                "type": "scatter", "mode": "lines", "x": values(run.series["t"]), "y": values(run.series["tau_d"]),
                "name": label, "legendgroup": label, "showlegend": panel == 0,
                "line": {"color": "#999999", "width": 1, "dash": "dot"}, "meta": {"role": "disturbance"},
            }))
    return traces


def _limit_traces(runs: Sequence[FigureRun]) -> list[tuple[int, dict[str, Any]]]:
    """±τ_max of each distinct actuator limit of the runs (wmrlab.core.limits), across the runs' time span."""
    limits: dict[float, TorqueLimit] = {}  # one pair of lines per value, named by its first source
    for run in runs:
        limit = actuator_torque_limit(run.scenario)
        limits.setdefault(limit.value, limit)
    ts = [float(run.series["t"][i]) for run in runs if len(run.series["t"]) for i in (0, -1)]
    if not ts:
        return []
    span = [min(ts), max(ts)]
    traces = []
    for limit in limits.values():
        label = f"±τ_max {limit.value:g} N·m ({limit.source})"
        for panel in (0, 1):
            for sign in (1, -1):
                traces.append((panel, {
                    "type": "scatter", "mode": "lines", "x": span, "y": [sign * limit.value] * 2, "name": label,
                    "legendgroup": label, "showlegend": panel == 0 and sign == 1, "hoverinfo": "name",
                    "line": {"color": LIMIT_COLOUR, "width": 1, "dash": "dash"},
                    "meta": {"role": "limit", "limit": limit.value},
                }))
    return traces


TORQUE_PANELS = (Panel("τ_r [N·m]", (Series("tau_r"),)), Panel("τ_l [N·m]", (Series("tau_l"),)))
MACHINE_PANELS = (
    Panel("i_r [A]", (Series("i_r"),)), Panel("i_l [A]", (Series("i_l"),)),
    Panel("u_r [V]", (Series("u_r"),)), Panel("u_l [V]", (Series("u_l"),)),
)
MACHINE_HEADING = "Wheel currents and motor voltages (runs with DC motors)"


def torque_extras(runs: Sequence[FigureRun]) -> list[tuple[int, dict[str, Any]]]:
    return _disturbance_traces(runs) + _limit_traces(runs)


def torque_heading(extra: Sequence[tuple[int, dict[str, Any]]]) -> str:
    if any(t["meta"]["role"] == "disturbance" for _, t in extra):
        return "Wheel torques τ_r, τ_l, the disturbance τ_d and the actuator limit"
    return "Wheel torques τ_r, τ_l and the actuator limit"


def torque_figure(runs: Sequence[FigureRun]) -> Figure:
    extra = torque_extras(runs)
    return stacked(runs, TORQUE_PANELS, torque_heading(extra), extra)


def machine_figure(runs: Sequence[FigureRun]) -> Figure:
    """Wheel currents and motor voltages of the runs driven by DC motors (no traces when none is)."""
    return stacked(motor_runs(runs), MACHINE_PANELS, MACHINE_HEADING)


def motor_runs(runs: Sequence[FigureRun]) -> list[FigureRun]:
    """The runs driven by DC motors: every run of the realism layers stores currents and voltages, zero
    without motors (sampled control alone), which the figure does not draw."""
    return [r for r in runs if has_dc_motors(r)]


def has_dc_motors(run: FigureRun) -> bool:
    """Currents and voltages stored, and its scenario's actuator a dc_motor or, when the scenario does not say
    so (a run handed without it), any of them not zero."""
    if "i_r" not in run.series:
        return False
    if (run.scenario.get("actuator") or {}).get("type") == "dc_motor":
        return True
    return any(np.any(np.nan_to_num(run.series[c]) != 0) for c in ("i_r", "i_l", "u_r", "u_l") if c in run.series)


RUN_FIGURES: dict[str, Callable[[Sequence[FigureRun]], Figure]] = {
    "path": path_figure, "errors": error_figure, "velocities": velocity_figure, "torques": torque_figure,
    "machine": machine_figure,
}
