"""A stored series read one channel a block of samples at a time, never whole (for downloads that stream).

`wmrlab.db.series` lays the values out channel by channel, each float64 split into byte planes: five raw
planes, then three zlib-compressed ones in one stream. A block of one channel is a slice of each raw plane,
read from the database by offset, and a stretch of each compressed plane: an inflate cursor per (plane,
channel) — a copy of the decompressor taken where that stretch starts, found by one pass over the stream that
keeps nothing — goes on from where the previous block stopped. Memory: a block and ~40 KB per cursor.
"""

from __future__ import annotations

import zlib
from collections.abc import Callable, Iterator, Sequence

import numpy as np

from wmrlab.db.series import RAW_PLANES, ENCODING

BLOCK_SAMPLES = 65_536
_INPUT_BYTES = 65_536  # compressed bytes read at a time
_HIGH_PLANES = 8 - RAW_PLANES

# (offset, length) ranges of the stored bytes -> those bytes; each call may open its own read transaction
ReadRanges = Callable[[Sequence[tuple[int, int]]], list[bytes]]


class _Inflater:
    """A position in the compressed planes' stream: decompresses the next `n` bytes on demand."""

    def __init__(self, read: ReadRanges, position: int, inflater=None, tail: bytes = b""):
        self._read = read
        self._position = position  # the next compressed byte not read yet
        self._inflater = inflater or zlib.decompressobj()
        self._tail = tail  # compressed bytes read but not consumed

    def copy(self) -> _Inflater:
        return _Inflater(self._read, self._position, self._inflater.copy(), self._tail)

    def take(self, n: int) -> bytes:
        out = bytearray()
        while len(out) < n:
            if not self._tail:
                (self._tail,) = self._read([(self._position, _INPUT_BYTES)])
                self._position += len(self._tail)
                if not self._tail:
                    raise ValueError("series: the stored bytes end before the values do")
            out += self._inflater.decompress(self._tail, n - len(out))
            self._tail = self._inflater.unconsumed_tail
        return bytes(out)

    def skip(self, n: int) -> None:
        while n > 0:
            n -= len(self.take(min(n, 1 << 20)))


class SeriesBlocks:
    """The stored series of one run: `channels`, `samples`, and `blocks(channel)`, its values in order."""

    def __init__(self, read: ReadRanges, channels: Sequence[str], samples: int, encoding: str = ENCODING,
                 block_samples: int = BLOCK_SAMPLES):
        if encoding != ENCODING:
            raise ValueError(f"unknown series encoding {encoding!r}")
        self.channels = tuple(channels)
        self.samples = samples
        self._read = read
        self._block = block_samples
        self._count = samples * len(self.channels)
        self._starts: list[_Inflater] | None = None

    def _high_starts(self) -> list[_Inflater]:
        """Where each (high plane, channel) stretch starts in the compressed stream, found once."""
        if self._starts is None:
            walker = _Inflater(self._read, RAW_PLANES * self._count)
            starts = []
            for _ in range(_HIGH_PLANES * len(self.channels)):
                starts.append(walker.copy())
                walker.skip(self.samples)
            self._starts = starts
        return self._starts

    def blocks(self, channel: str) -> Iterator[np.ndarray]:
        """The values of `channel` (a stored one), `block_samples` at a time."""
        c = self.channels.index(channel)
        starts = self._high_starts()
        high = [starts[q * len(self.channels) + c].copy() for q in range(_HIGH_PLANES)]
        for first in range(0, self.samples, self._block):
            n = min(self._block, self.samples - first)
            planes = np.empty((8, n), dtype=np.uint8)
            raw = self._read([(p * self._count + c * self.samples + first, n) for p in range(RAW_PLANES)])
            for p, data in enumerate(raw):
                if len(data) != n:
                    raise ValueError("series: the stored bytes end before the values do")
                planes[p] = np.frombuffer(data, dtype=np.uint8)
            for q, inflater in enumerate(high):
                planes[RAW_PLANES + q] = np.frombuffer(inflater.take(n), dtype=np.uint8)
            yield planes.T.copy().view("<f8").reshape(n)
