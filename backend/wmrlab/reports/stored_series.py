"""A stored run's series as a download that streams: CSV or JSON written a block of samples at a time from
the blocks it is handed (read by the storage layer's `selection.run_blocks`), never whole in memory.

The text is that of `wmrlab.reports.exports.export_timeseries` byte for byte (both are written by
`series_csv_chunks` and `series_json_chunks`); only the MATLAB file is built whole.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from wmrlab.records.runs import RunRecord
from wmrlab.reports.exports import download_name
from wmrlab.reports.render import MEDIA_TYPES, SUFFIXES
from wmrlab.reports.render.cells import check_precision
from wmrlab.reports.run_series import series_metadata
from wmrlab.reports.timeseries import (DERIVED_FROM, check_timeseries_format, derived, selected_channels,
                                       series_csv_chunks, series_json_chunks)



class SampleBlocks(Protocol):
    """A stored series read a block of samples at a time (as the storage layer's `series_blocks` hands it
    out)."""

    channels: tuple[str, ...] | list[str]
    samples: int

    def blocks(self, channel: str) -> Iterator[np.ndarray]: ...

STREAMED_FORMATS = ("csv", "json")


class StoredRunSeries:
    """The `channels` chosen from a stored series (derived ones computed block by block from theirs)."""

    def __init__(self, stored: SampleBlocks, channels: list[str], run: Mapping, scenario: Mapping):
        self.stored = stored
        self.channels = tuple(channels)
        self.samples = stored.samples
        self.run = run
        self.scenario = scenario

    def blocks(self, channel: str) -> Iterator:
        if channel in self.stored.channels:
            yield from self.stored.blocks(channel)
            return
        inputs = DERIVED_FROM[channel]
        for columns in zip(*(self.stored.blocks(c) for c in inputs)):
            block = dict(zip(inputs, columns))
            yield derived(channel, block.__getitem__, self.scenario)


@dataclass(frozen=True)
class StreamedExport:
    chunks: Iterator[bytes]
    media_type: str
    filename: str


def stored_run_series(record: RunRecord, stored: SampleBlocks, channels: str | None = None) -> StoredRunSeries:
    """The run's `channels` (all by default) from its record and its stored series' blocks."""
    return StoredRunSeries(stored, selected_channels(stored.channels, channels), series_metadata(record),
                           record.scenario or {})


def stream_timeseries(record: RunRecord, stored: SampleBlocks, *, fmt: str = "csv", channels: str | None = None,
                      precision: int | None = None) -> StreamedExport:
    """`export_timeseries` as chunks of bytes, for `fmt` in STREAMED_FORMATS; bad fields raise at once."""
    check_timeseries_format(fmt)
    if fmt not in STREAMED_FORMATS:
        raise ValueError(f"format {fmt!r} is not streamed")
    if precision is not None:
        check_precision(precision)
    series = stored_run_series(record, stored, channels)
    text = series_csv_chunks(series, precision) if fmt == "csv" else series_json_chunks(series, precision)
    return StreamedExport((part.encode("utf-8") for part in text), MEDIA_TYPES[fmt],
                          download_name(f"run-{record.id}-timeseries", SUFFIXES[fmt]))
