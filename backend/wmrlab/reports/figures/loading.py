"""Runs as figures draw them: each run's channels on one time grid, cut to a time window and sampled for
plotting (every bucket's minimum and maximum of every channel kept, see `downsample`)."""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import replace
from typing import Any

import numpy as np

from wmrlab.records.runs import RunRecord, StoredRun
from wmrlab.reports.figures.compare import CHANNELS, MACHINE_CHANNELS
from wmrlab.reports.figures.downsample import minmax_indices
from wmrlab.reports.figures.runs import FigureRun
from wmrlab.reports.figures.window import TimeWindow
from wmrlab.reports.run_series import figure_series
from wmrlab.reports.timeseries import ChannelSeries

MAX_POINTS = 3000  # samples per trace on the page and in an export


def figure_run(record: RunRecord, series: ChannelSeries, window: TimeWindow = TimeWindow(),
               max_points: int = MAX_POINTS) -> FigureRun:
    """A stored run's record and series as a figure draws them."""
    return series_figure_run(record.id, record.controller, series, record.scenario or {}, dict(record.gains),
                             record.tuning_id, window, max_points)


def series_figure_run(run_id: int, controller: str, series: ChannelSeries, scenario: Mapping[str, Any],
                      gains: Mapping[str, float] | None = None, tuning_id: int | None = None,
                      window: TimeWindow = TimeWindow(), max_points: int = MAX_POINTS) -> FigureRun:
    """A run's series, stored or just simulated, as a figure draws it: cut to `window`, sampled for plotting."""
    available = [c for c in CHANNELS if c in series.channels or c in ("e_pose", "tau_d")]
    available += [c for c in MACHINE_CHANNELS if c in series.channels]
    columns = np.column_stack([series.column(c) for c in available])
    t = series.column("t")
    keep = np.flatnonzero(window.mask(t))
    rows = keep[minmax_indices(columns[keep], max_points)] if keep.size else keep
    data = {"t": t[rows], **{c: columns[rows, i] for i, c in enumerate(available)}}
    return FigureRun(id=run_id, controller=controller, series=data, scenario=scenario, gains=dict(gains or {}),
                     tuning_id=tuning_id)


def downsampled(run: FigureRun, max_points: int = MAX_POINTS) -> FigureRun:
    """A run loaded at full resolution, sampled for plotting as `figure_run` samples it (the same rows)."""
    channels = [c for c in run.series if c != "t"]
    if not channels or len(run.series["t"]) <= max_points:
        return run
    rows = minmax_indices(np.column_stack([run.series[c] for c in channels]), max_points)
    return replace(run, series={"t": run.series["t"][rows], **{c: run.series[c][rows] for c in channels}})


def figure_runs(stored: Iterable[StoredRun], window: TimeWindow = TimeWindow(),
                max_points: int = MAX_POINTS) -> list[FigureRun]:
    """The runs handed (records with their series), in that order, cut to `window` and sampled, unstyled."""
    return [figure_run(run.record, figure_series(run), window, max_points) for run in stored]
