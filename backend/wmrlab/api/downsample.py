"""Downsampling long series for plotting on one shared time grid, keeping every channel's extrema.

The samples are cut into equal buckets; in each bucket the indices of the minimum and the maximum of every
requested channel are kept (plus the first and last sample). Peaks and troughs therefore survive in every
channel, and all channels stay on the same time stamps.
"""

from __future__ import annotations

import numpy as np


def minmax_indices(columns: np.ndarray, max_points: int) -> np.ndarray:
    """Sorted sample indices (at most `max_points`) of a (samples, channels) array."""
    samples, channels = columns.shape
    if samples <= max_points:
        return np.arange(samples)
    buckets = max(1, (max_points - 2) // (2 * max(1, channels)))
    edges = np.linspace(0, samples, buckets + 1).astype(np.int64)
    keep = [np.array([0, samples - 1])]
    width = int(np.max(np.diff(edges)))
    starts = edges[:-1]
    offsets = starts[:, None] + np.arange(width)[None, :]
    valid = offsets < edges[1:, None]
    offsets = np.minimum(offsets, samples - 1)
    for c in range(channels):
        values = columns[offsets, c]
        low = np.where(valid, np.nan_to_num(values, nan=np.inf), np.inf)
        high = np.where(valid, np.nan_to_num(values, nan=-np.inf), -np.inf)
        rows = np.arange(buckets)
        keep.append(offsets[rows, np.argmin(low, axis=1)])
        keep.append(offsets[rows, np.argmax(high, axis=1)])
    return np.unique(np.concatenate(keep))
