"""The background-results worker comes back after it was killed, outlives the request thread that started it,
and a stopping server does not wait for it."""

from __future__ import annotations

import os
import signal
import threading
import time

from tests.api.test_background import _settled, square_elsewhere
from tests.processes import alive
from wmrlab.api.background import BackgroundResults
from wmrlab.parent_death import PARENT_VARIABLE


def square_in_three_seconds(x: int) -> tuple[int, int]:
    time.sleep(3.0)  # outlives the request thread that started its worker
    return square_elsewhere(x)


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


def test_a_worker_started_from_a_request_thread_outlives_that_thread_beside_a_job_pool(monkeypatch):
    """The job pool names the server in PARENT_VARIABLE for its forkserver to die with it; a background worker
    spawned from a request's thread is the server's child with that environment too, but is not the forkserver:
    it must not die when that thread ends (the kernel's parent-death signal follows the starting thread)."""
    monkeypatch.setenv(PARENT_VARIABLE, str(os.getpid()))  # as `pool_context` leaves it in the server
    results = BackgroundResults()
    try:
        def request() -> None:  # a request's thread: starts the worker, then ends while it computes
            assert results.get("slow", square_in_three_seconds, 5).state == "computing"
            _worker(results)
            time.sleep(1.0)  # the worker has imported its initializer's module by now

        thread = threading.Thread(target=request)
        thread.start()
        thread.join()
        outcome = _settled(results, "slow", square_in_three_seconds, 5)
        assert outcome.state == "ready", outcome.error
        assert outcome.value[0] == 25
    finally:
        results.close()
