"""The background-results worker comes back after it was killed, and a stopping server does not wait for it."""

from __future__ import annotations

import os
import signal
import time

from tests.api.test_background import _settled, square_elsewhere
from tests.processes import alive
from wmrlab.api.background import BackgroundResults


def sleep_then_square(x: int) -> tuple[int, int]:
    time.sleep(600)  # killed long before
    return square_elsewhere(x)


def _worker(results: BackgroundResults, timeout: float = 60.0) -> int:
    deadline = time.monotonic() + timeout
    while not results.pids():
        assert time.monotonic() < deadline, "no worker process started"
        time.sleep(0.05)
    return results.pids()[0]


def test_a_killed_worker_fails_its_computation_and_the_next_request_computes_in_a_new_one():
    results = BackgroundResults()
    try:
        assert results.get("slow", sleep_then_square, 3).state == "computing"
        killed = _worker(results)
        os.kill(killed, signal.SIGKILL)
        failed = _settled(results, "slow", sleep_then_square, 3)
        assert failed.state == "failed" and "BrokenProcessPool" in failed.error
        ready = _settled(results, "quick", square_elsewhere, 4)  # the next request: a new worker, not a 500
        value, pid = ready.value
        assert ready.state == "ready" and value == 16 and pid != killed and alive(pid)
    finally:
        results.close()


def test_closing_kills_a_worker_in_the_middle_of_a_long_computation():
    results = BackgroundResults()
    results.get("slow", sleep_then_square, 3)
    worker = _worker(results)
    started = time.monotonic()
    results.close()
    assert time.monotonic() - started < 5 and not alive(worker)
