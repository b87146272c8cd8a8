"""A stored run's series as the exports and figures read it: the stored channels and values, with what an
export says of the run (its id, name, controller, gains, metrics and hashes) and its scenario."""

from __future__ import annotations

from wmrlab.records.runs import RunRecord, StoredRun
from wmrlab.reports.timeseries import ChannelSeries


def series_metadata(record: RunRecord) -> dict:
    """What a run's series export says of the run: id, name, controller, gains, metrics, hashes."""
    return {"id": record.id, "name": record.name, "controller": record.controller,
            "gains": dict(record.gains), "metrics": dict(record.metrics), "diverged": record.diverged,
            "diverged_at": record.diverged_at, "scenario_hash": record.scenario_hash,
            "content_hash": record.content_hash, "tags": list(record.tags)}


def run_series(stored: StoredRun) -> ChannelSeries:
    """The run's full-resolution series with the metadata the .mat and JSON exports carry."""
    return ChannelSeries(stored.channels, stored.values, run=series_metadata(stored.record),
                     scenario=stored.record.scenario or {})


def figure_series(stored: StoredRun) -> ChannelSeries:
    """The run's series as a figure reads it (its scenario for the derived channels, no export metadata)."""
    return ChannelSeries(stored.channels, stored.values, scenario=stored.record.scenario or {})
