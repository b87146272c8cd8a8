"""Results computed in a background process: computing, then ready; a failure is reported and retried."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time

from tests.processes import alive, children
from wmrlab.api.background import BackgroundResults

# starts the worker from a thread other than the main one (as a request does), prints its id and waits
STARTER = """
import os, sys, threading, time
from wmrlab.api.background import BackgroundResults
results = BackgroundResults()
threading.Thread(target=results.get, args=("pid", os.getpid)).start()
while (outcome := results.get("pid", os.getpid)).state == "computing":
    time.sleep(0.05)
print(outcome.value, flush=True)
sys.stdin.read()
"""


def square_elsewhere(x: int) -> tuple[int, int]:
    return x * x, os.getpid()


def square_slowly(x: int) -> tuple[int, int]:
    time.sleep(0.5)  # still computing when asked right after the submission
    return square_elsewhere(x)


def fail(x: int) -> None:
    raise ValueError(f"no result for {x}")


def _settled(results: BackgroundResults, key, compute, *args, timeout: float = 120.0):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        outcome = results.get(key, compute, *args)
        if outcome.state != "computing":
            return outcome
        time.sleep(0.05)
    raise AssertionError("still computing")


def test_a_result_is_computed_once_in_another_process():
    results = BackgroundResults()
    try:
        assert results.get("a", square_elsewhere, 7).state == "computing"
        ready = _settled(results, "a", square_elsewhere, 7)
        value, pid = ready.value
        assert ready.state == "ready" and value == 49 and pid != os.getpid()
        assert results.get("a", square_elsewhere, 8).value == (49, pid)  # the key's result, not computed again
    finally:
        results.close()


def test_a_failure_names_the_error_and_the_next_request_computes_again():
    results = BackgroundResults()
    try:
        failed = _settled(results, "b", fail, 3)
        assert failed.state == "failed" and failed.error == "ValueError: no result for 3"
        assert results.get("b", square_slowly, 3).state == "computing"  # a new attempt
        assert _settled(results, "b", square_slowly, 3).value[0] == 9
    finally:
        results.close()


def test_a_server_killed_with_sigkill_leaves_neither_the_worker_nor_its_resource_tracker_behind():
    starter = subprocess.Popen([sys.executable, "-c", STARTER], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                               text=True)
    left: list[int] = []
    try:
        worker = int(starter.stdout.readline())
        left = children(starter.pid)  # the worker and the resource tracker
        assert worker in left and alive(worker)
        os.kill(starter.pid, signal.SIGKILL)
        starter.wait(timeout=10)
        deadline = time.monotonic() + 15
        while any(alive(p) for p in left) and time.monotonic() < deadline:
            time.sleep(0.1)
        assert [p for p in left if alive(p)] == []
    finally:
        starter.kill()
        for pid in left:
            if alive(pid):
                os.kill(pid, signal.SIGKILL)
