"""Streams onto one time base: linear interpolation between logged samples, except across a gap (an interval
longer than GAP_FACTOR median periods) or next to an outlier, where the channel stays NaN."""

from __future__ import annotations

import numpy as np

from wmrlab.errors import SpecError
from wmrlab.logs.series import Gap, LogSeries, Outlier
from wmrlab.logs.stream import Stream

GAP_FACTOR = 3.0  # an interval between messages this many median periods long is a gap
# an outlier: off the median of its 2·OUTLIER_HALF_WINDOW neighbours by more than OUTLIER_SIGMAS robust
# standard deviations of those differences, more than OUTLIER_SPREAD times the neighbours' own range (a fast
# but real transient moves its neighbours too) and more than OUTLIER_SPAN of the channel's 1–99 % range
OUTLIER_HALF_WINDOW = 3
OUTLIER_SIGMAS = 10.0
OUTLIER_SPREAD = 3.0
OUTLIER_SPAN = 0.01


def outliers(t: np.ndarray, values: np.ndarray) -> np.ndarray:
    """A mask of the samples far off the median of their neighbours (see the module's constants)."""
    n, h = values.size, OUTLIER_HALF_WINDOW
    finite = np.isfinite(values)
    if n < 2 * h + 1 or finite.sum() < 2 * h + 1:
        return np.zeros(n, bool)
    padded = np.pad(values, h, mode="edge")
    windows = np.lib.stride_tricks.sliding_window_view(padded, 2 * h + 1)
    neighbours = np.delete(windows, h, axis=1)
    deviation = values - np.nanmedian(neighbours, axis=1)
    spread = 1.4826 * np.nanmedian(np.abs(deviation[finite]))
    low, high = np.nanpercentile(values, [1, 99])
    limit = max(OUTLIER_SIGMAS * spread, OUTLIER_SPAN * (high - low), 1e-12)
    local = np.nanmax(neighbours, axis=1) - np.nanmin(neighbours, axis=1)
    return finite & (np.abs(deviation) > np.maximum(limit, OUTLIER_SPREAD * local))


def _bracket_ok(base: np.ndarray, t: np.ndarray, good: np.ndarray, longest: float) -> np.ndarray:
    """Where on `base` both logged samples around it are good and no further apart than `longest`."""
    tolerance = 1e-6 * longest  # a time base sample this close to a logged one is that one
    j = np.clip(np.searchsorted(t, base + tolerance, side="right"), 1, t.size - 1)
    before, after = j - 1, j
    exact = np.abs(base - t[before]) <= tolerance
    ok = good[before] & (exact | (good[after] & (t[after] - t[before] <= longest)))
    return ok & (base >= t[0] - tolerance) & (base <= t[-1] + tolerance)


def _gaps(stream: Stream, channels: dict[str, np.ndarray], longest: float) -> list[Gap]:
    found: dict[tuple[float, float], list[str]] = {}
    for name, good in channels.items():
        times = stream.t[good]
        for i in np.flatnonzero(np.diff(times) > longest):
            found.setdefault((float(times[i]), float(times[i + 1])), []).append(name)
    return [Gap(stream.topic, start, end, tuple(names)) for (start, end), names in sorted(found.items())]


def resample(source: str, streams: list[Stream], rate: float | None = None) -> LogSeries:
    """The streams on one time base over the span all of them cover, at `rate` [Hz] (default: the fastest
    stream's median rate)."""
    streams = [s for s in streams if s.count >= 2 and s.values]
    if not streams:
        raise SpecError("log", source, "has no topic wmrlab reads with two messages or more (`wmrlab log "
                                       "inspect` lists its topics)")
    if rate is None:
        rate = 1.0 / min(s.period() for s in streams)
    if not np.isfinite(rate) or not 0 < rate <= 1e5:
        raise SpecError("rate", rate, "allowed: 0 < rate <= 100000 Hz")
    start, end = max(float(s.t[0]) for s in streams), min(float(s.t[-1]) for s in streams)
    if end <= start:
        raise SpecError("log", source, "its topics do not overlap in time")
    base = start + np.arange(int(np.floor((end - start) * rate + 1e-9)) + 1) / rate
    channels, sources, gaps, far = {}, {}, [], []
    for stream in streams:
        longest = GAP_FACTOR * stream.period()
        good_by_channel = {}
        for name, values in stream.values.items():
            if not np.isfinite(values).any():
                continue  # a field the messages do not carry (e.g. an empty effort array)
            bad = outliers(stream.t, values)
            far += [Outlier(stream.topic, name, float(stream.t[i]), float(values[i]))
                    for i in np.flatnonzero(bad)]
            good = np.isfinite(values) & ~bad
            good_by_channel[name] = good
            resampled = (np.interp(base, stream.t[good], values[good]) if good.sum() >= 2
                         else np.full(base.size, np.nan))
            resampled[~_bracket_ok(base, stream.t, good, longest)] = np.nan
            channels[name], sources[name] = resampled, stream.topic
        gaps += _gaps(stream, good_by_channel, longest)
    return LogSeries(source, base, channels, sources, gaps, sorted(far, key=lambda o: (o.time, o.channel)))
