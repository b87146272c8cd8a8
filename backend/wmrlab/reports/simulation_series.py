"""A simulation that was never stored, as the time series that `wmrlab export timeseries` writes for a run."""

from __future__ import annotations

from wmrlab.reports.timeseries import ChannelSeries


def simulation_series(spec, result) -> ChannelSeries:
    """The channels of `result` (a core SimulationResult of scenario `spec`, a ScenarioSpec) with the same run
    and scenario metadata as a stored run's export, less the database's id and tags."""
    metrics = result.metrics.as_dict()
    run = {"name": spec.name, "controller": spec.controller, "gains": spec.full_gains(), "metrics": metrics,
           "diverged": bool(result.metrics.diverged), "diverged_at": result.metrics.diverged_at,
           "content_hash": spec.content_hash()}
    return ChannelSeries(tuple(result.channel_names), result.series, run=run, scenario=spec.normalised())
