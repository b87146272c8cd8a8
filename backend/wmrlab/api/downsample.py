"""Downsampling long series for plotting on one shared time grid, keeping every channel's extrema.

The samples are cut into equal buckets; in each bucket the indices of the minimum and the maximum of every
requested channel are kept (plus the first and last sample). Peaks and troughs therefore survive in every
channel, and all channels stay on the same time stamps. Channels often peak at the same samples, so the
bucket count is searched (doubling, then bisection) for the finest grid whose union of kept samples stays
within the budget: `max_points` bounds the samples returned, shared by all channels.
"""

from __future__ import annotations

import numpy as np


def minmax_indices(columns: np.ndarray, max_points: int) -> np.ndarray:
    """Sorted sample indices (at most `max_points`) of a (samples, channels) array."""
    samples, channels = columns.shape
    if samples <= max_points:
        return np.arange(samples)
    low = np.where(np.isnan(columns), np.inf, columns)
    high = np.where(np.isnan(columns), -np.inf, columns)
    fits = max(1, (max_points - 2) // (2 * max(1, channels)))  # always within the budget
    best = _bucket_extrema(low, high, fits)
    too_many = None
    while too_many is None and fits * 2 <= samples // 2:
        finer = _bucket_extrema(low, high, fits * 2)
        if finer.size > max_points:
            too_many = fits * 2
        else:
            best, fits = finer, fits * 2
    for _ in range(_BISECTIONS):
        if too_many is None or too_many - fits <= 1:
            break
        middle = (fits + too_many) // 2
        picked = _bucket_extrema(low, high, middle)
        if picked.size > max_points:
            too_many = middle
        else:
            best, fits = picked, middle
    return best


_BISECTIONS = 4


def _bucket_extrema(low: np.ndarray, high: np.ndarray, buckets: int) -> np.ndarray:
    """Indices of each bucket's minimum and maximum per channel (buckets of equal width; the last one is
    padded with the final sample, which leaves its extrema unchanged)."""
    samples, channels = low.shape
    width = -(-samples // buckets)
    pad = width * buckets - samples
    if pad:
        low = np.concatenate([low, np.repeat(low[-1:], pad, axis=0)])
        high = np.concatenate([high, np.repeat(high[-1:], pad, axis=0)])
    starts = (np.arange(buckets) * width)[:, None]
    lowest = low.reshape(buckets, width, channels).argmin(axis=1) + starts
    highest = high.reshape(buckets, width, channels).argmax(axis=1) + starts
    picked = np.concatenate([lowest.ravel(), highest.ravel(), [0, samples - 1]])
    return np.unique(np.minimum(picked, samples - 1))
