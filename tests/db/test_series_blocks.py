"""A stored series read a block at a time: the same values bit for bit as the whole read, across block
boundaries and non-finite values, on each backend, never asking the database for more than a block's bytes."""

from __future__ import annotations

import numpy as np

from tests.db.repositories.test_run_store import add, make_run
from wmrlab.db.repositories import RunStore
from wmrlab.db.series_blocks import SeriesBlocks


def test_blocks_of_each_channel_are_the_stored_values_bit_for_bit(db):
    rng = np.random.default_rng(3)
    values = np.cumsum(rng.normal(size=(10_007, 4)), axis=0)
    values[0, 0], values[5000, 2], values[-1, 3] = np.nan, np.inf, -0.0
    runs = RunStore(db)
    (run_id,) = add(runs, make_run(series=values))
    stored = runs.series_blocks(run_id)
    asked: list[int] = []

    def counted(ranges):
        asked.extend(length for _, length in ranges)
        return stored._read(ranges)

    blocks = SeriesBlocks(counted, stored.channels, stored.samples, block_samples=1000)
    channels, whole = runs.series(run_id)
    read = np.column_stack([np.concatenate(list(blocks.blocks(c))) for c in channels])
    assert read.view(np.uint64).tolist() == whole.view(np.uint64).tolist() == values.view(np.uint64).tolist()
    assert [len(b) for b in blocks.blocks("c1")] == [1000] * 10 + [7]
    assert max(asked) <= 65_536 < values.nbytes  # never the whole value at once


def test_a_channel_read_twice_or_alone_gives_the_same_values(db):
    values = np.arange(3000, dtype=float).reshape(1000, 3) ** 1.5
    runs = RunStore(db)
    (run_id,) = add(runs, make_run(series=values))
    blocks = runs.series_blocks(run_id)
    for _ in range(2):
        assert np.concatenate(list(blocks.blocks("c2"))).tolist() == values[:, 2].tolist()
