from __future__ import annotations

import os

import numba

from wmrlab.jobs.local_pool import LocalPoolExecutor
from wmrlab.settings import Settings


def test_pool_processes_share_the_cores_instead_of_oversubscribing_them(monkeypatch):
    monkeypatch.setattr(os, "cpu_count", lambda: 8)
    assert [Settings(workers=n).numba_threads() for n in (1, 2, 3, 8, 16)] == [8, 4, 2, 1, 1]
    executor = LocalPoolExecutor(2, numba_threads=1)
    executor.warm()  # starts both processes at once
    try:
        counts = {executor._pool.submit(numba.get_num_threads).result(timeout=120) for _ in range(4)}
        assert counts == {1}
        assert len(executor.pids()) == 2
    finally:
        executor.shutdown()
