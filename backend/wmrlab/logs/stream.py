"""One topic's messages as arrays: the time each was logged and the channels read from it."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True)
class Stream:
    """The messages of one topic: `t` [s] (the time each was logged, from the log's start) and each channel's
    value at those times (NaN where a message lacked it)."""

    topic: str
    msgtype: str
    t: np.ndarray
    values: dict[str, np.ndarray] = field(default_factory=dict)

    @property
    def count(self) -> int:
        return int(self.t.size)

    def period(self) -> float:
        """The median interval between messages [s] (NaN with fewer than two)."""
        return float(np.median(np.diff(self.t))) if self.t.size > 1 else float("nan")
