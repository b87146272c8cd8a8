"""Compact storage of a run's time series: float64 values split into byte planes, the high planes compressed.

The values are laid out channel by channel and each float64 split into its eight bytes ("planes"). The three
most significant planes (sign, exponent, top of the mantissa) vary slowly and shrink ~10× under zlib; the
five low planes are nearly random and are stored as they are, which keeps packing a 63,000 × 18 run to a few
tens of milliseconds. The values come back bit for bit.
"""

from __future__ import annotations

import zlib

import numpy as np

ENCODING = "f8-planes5-zlib1"
RAW_PLANES = 5  # little-endian bytes 0..4: low mantissa, stored uncompressed
_LEVEL = 1


def pack(series: np.ndarray) -> bytes:
    """(samples, channels) float array -> bytes."""
    columns = np.ascontiguousarray(np.asarray(series, dtype="<f8").T)
    planes = columns.view(np.uint8).reshape(-1, 8).T  # (8, samples·channels)
    raw = np.ascontiguousarray(planes[:RAW_PLANES]).tobytes()
    return raw + zlib.compress(np.ascontiguousarray(planes[RAW_PLANES:]).tobytes(), _LEVEL)


def unpack(data: bytes, samples: int, channels: int, encoding: str = ENCODING) -> np.ndarray:
    """The inverse of `pack`: a (samples, channels) float64 array."""
    if encoding != ENCODING:
        raise ValueError(f"unknown series encoding {encoding!r}")
    count = samples * channels
    split = RAW_PLANES * count
    high = zlib.decompress(data[split:])
    if len(data) < split or len(high) != (8 - RAW_PLANES) * count:
        raise ValueError(f"series: stored bytes do not hold {samples}×{channels} values")
    planes = np.empty((8, count), dtype=np.uint8)
    planes[:RAW_PLANES] = np.frombuffer(data, dtype=np.uint8, count=split).reshape(RAW_PLANES, count)
    planes[RAW_PLANES:] = np.frombuffer(high, dtype=np.uint8).reshape(8 - RAW_PLANES, count)
    return planes.T.copy().view("<f8").reshape(channels, samples).T
