"""Results computed in a background process: computing, then ready; a failure is reported and retried."""

from __future__ import annotations

import os
import time

from wmrlab.api.background import BackgroundResults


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
