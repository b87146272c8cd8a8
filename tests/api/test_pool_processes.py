"""The local pool's processes against a real `wmrlab serve`: a killed pool process costs an attempt only to its
own job, and a server killed with SIGKILL leaves no pool process behind."""

from __future__ import annotations

import json
import os
import signal
import sqlite3
import time
from pathlib import Path

from tests.api.live import LiveServer, wait_all
from tests.processes import alive, children

# a tuning of a few seconds: long enough to be killed while it runs
TUNING = {"controller": "bsc", "population": 20, "generations": 60, "scenario": {"duration": 2.0}}


def sqlite_url(tmp_path: Path) -> str:
    return f"sqlite:///{tmp_path / 'pool.sqlite'}"


def wait_until_both_run(db_path: Path, job_ids: list[int], attempts: int, timeout: float = 90.0) -> None:
    """Both jobs claimed `attempts` times and at least two generations into their latest attempt (read from
    the job events: a claim records a "running" status, a tuning one event per generation)."""
    deadline = time.monotonic() + timeout
    while True:
        with sqlite3.connect(db_path) as connection:
            events = connection.execute("SELECT job_id, event, data FROM job_events ORDER BY id").fetchall()
        ready = []
        for job_id in job_ids:
            claims = generations = 0
            for owner, event, data in events:
                if owner == job_id and event == "status" and json.loads(data)["status"] == "running":
                    claims, generations = claims + 1, 0
                elif owner == job_id and event == "generation":
                    generations += 1
            ready.append(claims == attempts and generations >= 2)
        if all(ready):
            return
        assert time.monotonic() < deadline, ready
        time.sleep(0.05)


def test_a_killed_pool_process_charges_an_attempt_only_to_the_job_it_was_running(tmp_path):
    server = LiveServer(sqlite_url(tmp_path), tmp_path / "server.log", workers=2)
    kills = 2
    try:
        with server.client() as client:
            ids = [client.post("/api/jobs", json={"kind": "tune", "spec": {**TUNING, "seed": s}}).json()["id"]
                   for s in (1, 2)]
            for kill in range(kills):
                wait_until_both_run(tmp_path / 'pool.sqlite', ids, kill + 1)
                pids = server.pool_pids()
                assert len(pids) == 2
                os.kill(pids[0], signal.SIGKILL)
            jobs = wait_all(client, ids, timeout=180)
    finally:
        server.stop()
    assert [j["status"] for j in jobs] == ["succeeded", "succeeded"], [j["error"] for j in jobs]
    # one attempt each to succeed, and one more for each kill, charged to the job in the killed process
    assert sum(j["attempts"] for j in jobs) == len(jobs) + kills, [(j["attempts"], j["error"]) for j in jobs]


def test_a_server_killed_with_sigkill_leaves_no_pool_process_behind(tmp_path):
    server = LiveServer(sqlite_url(tmp_path), tmp_path / "server.log", workers=2)
    try:
        with server.client() as client:
            ids = [client.post("/api/jobs", json={"kind": "tune", "spec": {**TUNING, "seed": s}}).json()["id"]
                   for s in (1, 2)]
            wait_until_both_run(tmp_path / 'pool.sqlite', ids, 1)
        helpers = children(server.process.pid)  # the forkserver and the resource tracker
        pool = server.pool_pids()
        assert len(helpers) >= 2 and len(pool) == 2
        os.kill(server.process.pid, signal.SIGKILL)  # the server alone, not its process group
        server.process.wait(timeout=10)
        deadline = time.monotonic() + 15
        while any(alive(p) for p in helpers + pool) and time.monotonic() < deadline:
            time.sleep(0.1)
        assert [p for p in helpers + pool if alive(p)] == []
    finally:
        server.stop()
