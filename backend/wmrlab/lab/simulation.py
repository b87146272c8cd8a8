"""`wmrlab.simulate(…)`: one scenario simulated, its metrics, its channels as a DataFrame, a .mat, a figure."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import TYPE_CHECKING, Literal

import numpy as np

from wmrlab.lab.inputs import Source, scenario_spec

if TYPE_CHECKING:
    import pandas as pd
    import plotly.graph_objects as go

    from wmrlab.core import SimulationResult
    from wmrlab.lab.log import Log
    from wmrlab.scenario import ScenarioSpec


# A metric's value: a number, whether the run diverged, or None where undefined (a settling time never reached)
Metric = float | int | bool | None
FigureKind = Literal["path", "errors", "velocities", "torques", "machine"]


@dataclass(frozen=True)
class Simulation:
    """A simulated scenario, as `simulate` returns it.

    Attributes
    ----------
    spec : ScenarioSpec
        The scenario that ran, with the controller and gains it ran with.
    result : SimulationResult
        The simulation core's result: every channel at every sample, up to the end or to divergence.
    metrics : Mapping[str, Metric]
        Every metric, read-only: ``rms_ex``, ``rms_ey``, ``rms_eth``, ``rms_epose``, ``itae``, ``iae``, ``ise``,
        ``peak_torque``, ``control_energy``, ``final_epose``, ``diverged``, …; with the realism layers also
        the machine's (``peak_current``, ``electrical_energy``, …). `GET /api/metrics` defines each.
    """

    spec: ScenarioSpec
    result: SimulationResult
    metrics: Mapping[str, Metric] = field(init=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "metrics", MappingProxyType(self.result.metrics.as_dict()))

    @property
    def controller(self) -> str:
        """The controller's registry name (``"bsc_npid"``)."""
        return self.spec.controller

    @property
    def disturbance(self) -> tuple[float, float]:
        """(amplitude [N·m], frequency [rad/s]) of τ_d = A·sin(f t)."""
        return self.spec.disturbance.amplitude, self.spec.disturbance.frequency

    @property
    def gains(self) -> dict[str, float]:
        """Every gain the controller ran with, by name: the scenario's, else the controller's defaults."""
        return self.spec.full_gains()

    def channel(self, name: str) -> np.ndarray:
        """One channel (`t`, `x`, …, `tau_l`, or the derived `e_pose`, `tau_d`) at every sample."""
        return self._series().column(name)

    def _series(self):
        from wmrlab.reports.simulation_series import simulation_series

        return simulation_series(self.spec, self.result)

    def to_pandas(self) -> pd.DataFrame:
        """A DataFrame indexed by `t` [s], one column per channel (with e_pose), units in `.attrs["units"]`."""
        from wmrlab.lab.frames import pandas
        from wmrlab.reports.timeseries import CHANNEL_UNITS

        series = self._series().select(self._channels())  # t first
        frame = pandas().DataFrame(series.values[:, 1:], columns=list(series.channels[1:]),
                                   index=pandas().Index(series.values[:, 0], name="t"))
        frame.attrs["units"] = {c: CHANNEL_UNITS.get(c, "") for c in series.channels}
        frame.attrs["controller"] = self.controller
        return frame

    def _channels(self) -> list[str]:
        from wmrlab.core.simulate import CHANNELS

        return [*CHANNELS, "e_pose"]

    def to_mat(self, path: str | Path) -> Path:
        """Write the MATLAB .mat of `wmrlab export timeseries --format mat` (column vectors `t`, `x`, …,
        `e_pose`, a `run` and a `scenario` struct); returns the path."""
        from wmrlab.reports.mat import series_mat

        path = Path(path)
        path.write_bytes(series_mat(self._series()))
        return path

    def plot(self, kind: FigureKind = "path", *others: Simulation | Log) -> go.Figure:
        """A figure of this run, and of `others` (runs or logs) beside it (see `plot`); a notebook shows it
        inline."""
        return plot([self, *others], kind)

    def __repr__(self) -> str:
        return (f"Simulation({self.controller}, {self.spec.trajectory.type}, {self.spec.duration:g} s, "
                f"rms_epose={self.metrics['rms_epose']:.6g})")


def simulate(scenario: Source, *, controller: str | None = None, gains: Mapping[str, float] | None = None
             ) -> Simulation:
    """Simulate one scenario.

    Parameters
    ----------
    scenario : Source
        A preset name (``"thesis/eight-origin-bsc_npid"``), a path to a TOML or JSON scenario, a dict in the
        scenario schema, or a ScenarioSpec.
    controller : str, optional
        Another registered controller to run the scenario with, at its default gains (the scenario's gains
        belong to its own controller).
    gains : Mapping[str, float], optional
        Gains over the scenario's (or over the controller's defaults), by name.

    Returns
    -------
    Simulation
        The scenario as run, its metrics and its channels.

    Raises
    ------
    SpecValidationError
        When the scenario is not valid; each error names the field, the value and what is allowed.

    Examples
    --------
    >>> import wmrlab
    >>> run = wmrlab.simulate("thesis/linear-origin-bsc", gains={"kx": 12.0})
    >>> run.gains["kx"], run.metrics["diverged"]
    (12.0, False)
    """
    from wmrlab.core import simulate as run

    spec = scenario_spec(scenario)
    if controller is not None and controller != spec.controller:
        spec = spec.with_controller(controller)
    if gains:
        spec = spec.with_controller(spec.controller, {**spec.gains, **dict(gains)})
    return Simulation(spec, run(spec.to_setup()))


def plot(runs: Sequence[Simulation | Log], kind: FigureKind = "path", labels: Sequence[str] | None = None
         ) -> go.Figure:
    """One figure of several simulations, and of robots' logs beside them, as the dashboard and `wmrlab export
    figure` draw it.

    Parameters
    ----------
    runs : Sequence[Simulation or Log]
        The runs to draw, e.g. the three controllers on one scenario; each controller in its own colour. A
        log (`wmrlab.log`) is drawn as a run of its own, in grey, named by its file: its logged x, y
        ("path"), v, ω and commands ("velocities"), efforts ("torques") or currents and voltages
        ("machine").
    kind : {"path", "errors", "velocities", "torques", "machine"}
        The x–y paths over the reference, the tracking errors, v and ω against their commands, the wheel
        torques, or the motors' currents and voltages (runs with the realism layers).
    labels : Sequence[str], optional
        Legend entries in place of the ones made from what differs between the runs.

    Returns
    -------
    plotly.graph_objects.Figure
        Drawn from the figure definitions the dashboard and the exports share (`wmrlab.reports.figures`).

    Raises
    ------
    SpecError
        For an unknown kind, a kind a log has no channels for (naming those it has), or a run that is neither
        a Simulation nor a Log.

    Examples
    --------
    >>> import wmrlab
    >>> runs = [wmrlab.simulate("thesis/linear-origin-bsc", controller=c) for c in ("bsc", "bsc_npid")]
    >>> figure = wmrlab.plot(runs, "errors")
    """
    import plotly.graph_objects as go

    from wmrlab.errors import SpecError
    from wmrlab.lab.log import Log
    from wmrlab.reports.figures.compare import RUN_FIGURES
    from wmrlab.reports.figures.loading import series_figure_run
    from wmrlab.reports.figures.runs import styled

    if kind not in RUN_FIGURES:
        raise SpecError("kind", kind, f"allowed: {', '.join(RUN_FIGURES)}")
    figure_runs = []
    for number, run in enumerate(runs, start=1):
        if isinstance(run, Log):
            figure_runs.append(run._figure_run(number, kind))
            continue
        if not isinstance(run, Simulation):
            raise SpecError(f"runs[{number - 1}]", type(run).__name__, "a Simulation (wmrlab.simulate) or a "
                                                                       "Log (wmrlab.log)")
        series = run._series()
        figure_runs.append(series_figure_run(number, run.controller, series, series.scenario, run.gains))
    figure = RUN_FIGURES[kind](styled(figure_runs, labels))
    # a log has no reference: its empty reference line is left out
    figure["data"] = [trace for trace in figure["data"] if trace.get("meta", {}).get("role") != "reference"
                      or any(x is not None for x in trace["x"])]
    return go.Figure(figure)
