"""`wmrlab.simulate(…)`: one scenario simulated, its metrics, its channels as a DataFrame, a .mat, a figure."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import TYPE_CHECKING, Any

import numpy as np

from wmrlab.lab.inputs import Source, scenario_spec

if TYPE_CHECKING:
    from wmrlab.core import SimulationResult
    from wmrlab.scenario import ScenarioSpec


@dataclass(frozen=True)
class Simulation:
    """A simulated scenario: `spec` (normalised by `spec.normalised()`), the core's `result` (every channel at
    every sample, up to the end or to divergence) and `metrics`, a read-only mapping of every metric."""

    spec: ScenarioSpec
    result: SimulationResult
    metrics: Mapping[str, Any] = field(init=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "metrics", MappingProxyType(self.result.metrics.as_dict()))

    @property
    def controller(self) -> str:
        return self.spec.controller

    @property
    def disturbance(self) -> tuple[float, float]:
        """(amplitude [N·m], frequency [rad/s]) of τ_d = A·sin(f t)."""
        return self.spec.disturbance.amplitude, self.spec.disturbance.frequency

    @property
    def gains(self) -> dict[str, float]:
        return self.spec.full_gains()

    def channel(self, name: str) -> np.ndarray:
        """One channel (`t`, `x`, …, `tau_l`, or the derived `e_pose`, `tau_d`) at every sample."""
        return self._series().column(name)

    def _series(self):
        from wmrlab.reports.simulation_series import simulation_series

        return simulation_series(self.spec, self.result)

    def to_pandas(self) -> Any:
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

    def plot(self, kind: str = "path", *others: Simulation) -> Any:
        """A plotly Figure (`path`, `errors`, `velocities`, `torques` or `machine`) of this run, and of `others`
        beside it, as the dashboard and `wmrlab export figure` draw it; a notebook shows it inline."""
        return plot([self, *others], kind)

    def __repr__(self) -> str:
        return (f"Simulation({self.controller}, {self.spec.trajectory.type}, {self.spec.duration:g} s, "
                f"rms_epose={self.metrics['rms_epose']:.6g})")


def simulate(scenario: Source, *, controller: str | None = None, gains: Mapping[str, float] | None = None
             ) -> Simulation:
    """Simulate `scenario` — a path, a dict in the scenario schema, a ScenarioSpec or a preset name such as
    `"thesis/eight-origin-bsc_npid"` — optionally with another `controller` (its thesis gains) and/or `gains`
    over the scenario's."""
    from wmrlab.core import simulate as run

    spec = scenario_spec(scenario)
    if controller is not None and controller != spec.controller:
        spec = spec.with_controller(controller)
    if gains:
        spec = spec.with_controller(spec.controller, {**spec.gains, **dict(gains)})
    return Simulation(spec, run(spec.to_setup()))


def plot(runs: list[Simulation], kind: str = "path", labels: list[str] | None = None) -> Any:
    """One figure of several simulations (e.g. the three controllers on one scenario), from the figure
    definitions the dashboard and the exports use (`wmrlab.reports.figures`); `labels` replace the legend's."""
    import plotly.graph_objects as go

    from wmrlab.errors import SpecError
    from wmrlab.reports.figures.compare import RUN_FIGURES
    from wmrlab.reports.figures.loading import series_figure_run
    from wmrlab.reports.figures.runs import styled

    if kind not in RUN_FIGURES:
        raise SpecError("kind", kind, f"allowed: {', '.join(RUN_FIGURES)}")
    figure_runs = []
    for number, run in enumerate(runs, start=1):
        series = run._series()
        figure_runs.append(series_figure_run(number, run.controller, series, series.scenario, run.gains))
    return go.Figure(RUN_FIGURES[kind](styled(figure_runs, labels)))
