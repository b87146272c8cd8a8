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


def test_the_thesis_realistic_route_computes_again_after_its_worker_was_killed(tmp_path):
    from fastapi.testclient import TestClient

    from tests.api.conftest import api_settings
    from wmrlab.api import create_app

    with TestClient(create_app(api_settings(tmp_path / "db.sqlite"), dispatch=False)) as client:
        assert client.get("/api/thesis/realistic", params={"rate": 100}).status_code == 202
        results = client.app.state.services.cached("background", BackgroundResults)
        killed = _worker(results)
        os.kill(killed, signal.SIGKILL)
        deadline = time.monotonic() + 60
        while (answer := client.get("/api/thesis/realistic", params={"rate": 100})).status_code == 202:
            assert time.monotonic() < deadline, "still computing in a killed worker"
            time.sleep(0.05)
        assert answer.status_code == 500 and "BrokenProcessPool" in answer.text  # that computation was lost
        again = client.get("/api/thesis/realistic", params={"rate": 100})
        assert again.status_code == 202 and again.json()["status"] == "computing"  # a new worker took it
        assert _worker(results) != killed
