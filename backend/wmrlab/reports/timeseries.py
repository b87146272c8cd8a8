"""A run's time series for export: CSV and JSON at full resolution (or rounded), and the channels' units.

The channels are those of `wmrlab.core.simulate.CHANNELS` (whatever the stored run holds, in its order).
By default every value is written in its shortest round-trip form, so a CSV reads back bit for bit; a
`precision` writes that many decimals instead.
"""

from __future__ import annotations

import io
import json
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from wmrlab.errors import SpecError
from wmrlab.reports.render.csv_table import csv_text
from wmrlab.reports.table_model import rounded

CHANNEL_UNITS = {
    "t": "s", "x": "m", "y": "m", "theta": "rad", "x_r": "m", "y_r": "m", "theta_r": "rad",
    "v": "m/s", "omega": "rad/s", "v_c": "m/s", "omega_c": "rad/s",
    "e_x": "m", "e_y": "m", "e_theta": "rad", "e_v": "m/s", "e_omega": "rad/s",
    "tau_r": "N·m", "tau_l": "N·m", "e_pose": "m", "tau_d": "N·m",
}
DERIVED = ("e_pose", "tau_d")
DERIVED_FROM = {"e_pose": ("e_x", "e_y"), "tau_d": ("t",)}  # the stored channels each is computed from
TIMESERIES_FORMATS = ("csv", "json", "mat")


BLOCK_SAMPLES = 65_536  # samples per block of a series read for a streamed download
# samples per chunk of a streamed download: small, as each chunk is written holding the GIL, which the server's
# other requests wait for
CHUNK_SAMPLES = 4096


def selected_channels(available: Sequence[str], channels: Sequence[str] | str | None) -> list[str]:
    """The named channels in the order given (`t` first when it is not named), or all `available` for None;
    unknown names raise a SpecError listing the channels there are."""
    if channels is None:
        return list(available)
    if isinstance(channels, str):
        channels = [c.strip() for c in channels.split(",") if c.strip()]
    unknown = [c for c in channels if c not in available and c not in DERIVED]
    if unknown:
        raise SpecError("channels", unknown[0], f"allowed: {', '.join(tuple(available) + DERIVED)}")
    return list(dict.fromkeys((["t"] if "t" not in channels and "t" in available else []) + list(channels)))


def derived(channel: str, column, scenario: Mapping) -> np.ndarray:
    """A channel computed from stored ones, `column(name)` giving those (whole, or the same block of each)."""
    if channel == "e_pose":
        return np.hypot(column("e_x"), column("e_y"))  # position error, as in Metrics
    if channel == "tau_d":  # τ_d = amplitude · sin(frequency · t) on each wheel
        disturbance = scenario.get("disturbance") or {}
        return disturbance.get("amplitude", 0.0) * np.sin(disturbance.get("frequency", 0.0) * column("t"))
    raise KeyError(channel)


@dataclass(frozen=True)
class ChannelSeries:
    """`values[:, i]` is channel `channels[i]`. `run` carries the run's id, name, controller, gains,
    metrics and hashes; `scenario` the normalised scenario (both for the .mat metadata and JSON)."""

    channels: tuple[str, ...]
    values: np.ndarray
    run: Mapping = field(default_factory=dict)
    scenario: Mapping = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.values.ndim != 2 or self.values.shape[1] != len(self.channels):
            raise ValueError(f"series of shape {self.values.shape} for {len(self.channels)} channels")

    @property
    def samples(self) -> int:
        return int(self.values.shape[0])

    def select(self, channels: Sequence[str] | str | None) -> ChannelSeries:
        """The named channels in the order given (`t` first when it is not named); unknown names raise a
        SpecError listing the channels there are."""
        if channels is None:
            return self
        wanted = selected_channels(self.channels, channels)
        columns = [self.column(c) for c in wanted]
        return ChannelSeries(tuple(wanted), np.column_stack(columns), self.run, self.scenario)

    def column(self, channel: str) -> np.ndarray:
        if channel in self.channels:
            return self.values[:, self.channels.index(channel)]
        return derived(channel, self.column, self.scenario)

    def blocks(self, channel: str) -> Iterator[np.ndarray]:
        values = self.column(channel)
        for first in range(0, max(1, self.samples), BLOCK_SAMPLES):
            yield values[first:first + BLOCK_SAMPLES]


def _formatter(precision: int | None):
    if precision is None:
        return repr

    def fixed(value: float) -> str:
        text = f"{value:.{precision}f}"  # correctly rounded; only a negative zero needs mending
        return text[1:] if text[0] == "-" and not text.strip("-0.") else text

    return fixed


def series_csv(series: ChannelSeries, precision: int | None = None) -> str:
    """A header of channel names, then one line per sample; non-finite values are written as empty cells."""
    return "".join(series_csv_chunks(series, precision))


def series_csv_chunks(series, precision: int | None = None) -> Iterator[str]:
    """`series_csv` a block of samples at a time; `series` is a ChannelSeries or anything with its `channels`
    and `blocks(channel)` (wmrlab.reports.stored_series)."""
    fmt = _formatter(precision)
    yield ",".join(csv_text(c) for c in series.channels) + "\n"
    for columns in zip(*(series.blocks(c) for c in series.channels)):
        block = np.column_stack(columns)
        for first in range(0, len(block), CHUNK_SAMPLES):
            rows = block[first:first + CHUNK_SAMPLES]
            out = io.StringIO()
            finite = np.isfinite(rows).all()
            for row in rows.tolist():
                if finite:
                    out.write(",".join(map(fmt, row)) + "\n")
                else:
                    out.write(",".join(fmt(v) if np.isfinite(v) else "" for v in row) + "\n")
            yield out.getvalue()


def series_json(series: ChannelSeries, precision: int | None = None) -> str:
    """{run, channels, units, samples, series: {channel: [values]}}; non-finite values become null."""
    return "".join(series_json_chunks(series, precision))


def series_json_chunks(series, precision: int | None = None) -> Iterator[str]:
    """`series_json` a block of one channel at a time (the same text: each part written by `json.dumps`)."""
    def values(column: np.ndarray) -> list:
        if precision is None and np.isfinite(column).all():
            return column.tolist()
        return [None if not np.isfinite(v) else (v if precision is None else rounded(v, precision))
                for v in column.tolist()]

    def dumps(value) -> str:
        return json.dumps(value, ensure_ascii=False, separators=(",", ":"))

    yield (f'{{"run":{dumps(dict(series.run))},"channels":{dumps(list(series.channels))},'
           f'"units":{dumps({c: CHANNEL_UNITS.get(c, "") for c in series.channels})},'
           f'"samples":{dumps(int(series.samples))},"series":{{')
    for i, channel in enumerate(series.channels):
        yield ("," if i else "") + dumps(channel) + ":["
        first = True
        for block in series.blocks(channel):
            for start in range(0, len(block), CHUNK_SAMPLES):
                yield ("" if first else ",") + dumps(values(block[start:start + CHUNK_SAMPLES]))[1:-1]
                first = False
        yield "]"
    yield "}}\n"


def check_timeseries_format(fmt: str) -> str:
    if fmt not in TIMESERIES_FORMATS:
        raise SpecError("format", fmt, f"a time series is exported as one of: {', '.join(TIMESERIES_FORMATS)}")
    return fmt
