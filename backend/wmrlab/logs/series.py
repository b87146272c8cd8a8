"""A log on one time base: its channels resampled, with the gaps and outliers found while reading it."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from wmrlab.errors import SpecError
from wmrlab.logs.topics import CHANNEL_UNITS

if TYPE_CHECKING:
    import pandas as pd


@dataclass(frozen=True)
class Gap:
    """Messages of `topic` missing between `start` and `end` [s]: `channels` are NaN there."""

    topic: str
    start: float
    end: float
    channels: tuple[str, ...]

    def as_dict(self) -> dict:
        return {"topic": self.topic, "start": self.start, "end": self.end, "channels": list(self.channels)}


@dataclass(frozen=True)
class Outlier:
    """A logged value of `channel` at `time` [s] far off its neighbours: left out, NaN around it."""

    topic: str
    channel: str
    time: float
    value: float

    def as_dict(self) -> dict:
        return {"topic": self.topic, "channel": self.channel, "time": self.time, "value": self.value}


@dataclass(frozen=True)
class LogSeries:
    """A robot's log on the time base `t` [s] (from the log's start, every `1/rate` s).

    Attributes
    ----------
    source : str
        The log's file name.
    t : numpy.ndarray
        The time base [s].
    channels : dict of str to numpy.ndarray
        Each channel the log has (`x`, `y`, `theta`, `v`, `omega`, `v_c`, `omega_c`, `phi_r`, `phi_l`,
        `phi_dot_r`, `phi_dot_l`, `tau_r`, `tau_l`, the motors' currents `i_r`, `i_l` and voltages `u_r`,
        `u_l`) on the time base; NaN inside a gap or around an outlier, never filled.
    sources : dict of str to str
        The topic each channel came from.
    gaps, outliers : list
        What was found missing or far off, by topic and channel.
    """

    source: str
    t: np.ndarray
    channels: dict[str, np.ndarray]
    sources: dict[str, str] = field(default_factory=dict)
    gaps: list[Gap] = field(default_factory=list)
    outliers: list[Outlier] = field(default_factory=list)

    @property
    def rate(self) -> float:
        """Samples per second of the time base [Hz]."""
        return 1.0 / float(self.t[1] - self.t[0]) if self.t.size > 1 else float("nan")

    @property
    def duration(self) -> float:
        return float(self.t[-1] - self.t[0]) if self.t.size else 0.0

    def has(self, *names: str) -> bool:
        return all(name in self.channels for name in names)

    def column(self, name: str) -> np.ndarray:
        """One channel on the time base (`t` too); an unknown name is a SpecError listing those there are."""
        if name == "t":
            return self.t
        if name not in self.channels:
            raise SpecError("channel", name, f"allowed: t, {', '.join(self.channels)}")
        return self.channels[name]

    def window(self, start: float, end: float) -> LogSeries:
        """The part of the log with start <= t < end (gaps and outliers inside it)."""
        keep = (self.t >= start) & (self.t < end)
        return LogSeries(self.source, self.t[keep], {k: v[keep] for k, v in self.channels.items()},
                         self.sources, [g for g in self.gaps if g.end > start and g.start < end],
                         [o for o in self.outliers if start <= o.time < end])

    def to_pandas(self) -> pd.DataFrame:
        """A DataFrame indexed by `t` [s], one column per channel, units in `.attrs["units"]` (as a run's)."""
        try:
            import pandas as pd
        except ImportError:
            raise SpecError("to_pandas", "pandas",
                            "DataFrames need pandas: pip install 'wmrlab[notebook]'") from None
        frame = pd.DataFrame(self.channels, index=pd.Index(self.t, name="t"))
        frame.attrs["units"] = {"t": "s", **{c: CHANNEL_UNITS[c] for c in self.channels}}
        frame.attrs["source"] = self.source
        return frame
