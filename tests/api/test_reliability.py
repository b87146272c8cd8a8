"""Reliability with real processes on a temporary SQLite file: killed pool processes, a server stopped hard,
many concurrent clients, a separate worker process."""

from __future__ import annotations

import os
import re
import signal
import time
from concurrent.futures import ThreadPoolExecutor

import pytest

from tests.api.live import LiveProcess, LiveServer, wait_all
from tests.databases import backend_params, fresh_database

# long enough (a few seconds) that a process can be killed while it runs, even on a loaded machine
TUNING = {"controller": "bsc", "population": 20, "generations": 60, "seed": 5, "scenario": {"duration": 2.0}}


@pytest.fixture(params=backend_params())
def db_url(request, tmp_path) -> str:
    """An empty database on each backend: the server creates the schema."""
    with fresh_database(request.param, tmp_path, migrated=False) as url:
        yield url


def all_runs(client) -> list[dict]:
    page = client.get("/api/runs", params={"limit": 500}).json()
    assert page["total"] <= 500
    return page["items"]


def test_a_pool_process_killed_mid_job_is_replaced_and_the_job_completes_once(db_url, tmp_path):
    server = LiveServer(db_url, tmp_path / "server.log", workers=1)
    try:
        with server.client() as client:
            job = client.post("/api/jobs", json={"kind": "tune", "spec": TUNING}).json()
            deadline = time.monotonic() + 60
            while client.get(f"/api/tunings/{job['id']}").status_code == 404 or len(
                    client.get(f"/api/tunings/{job['id']}").json()["history"]) < 3:
                assert time.monotonic() < deadline
                time.sleep(0.05)
            pids = server.pool_pids()
            assert len(pids) == 1
            os.kill(pids[0], signal.SIGKILL)
            (done,) = wait_all(client, [job["id"]])
            assert done["status"] == "succeeded" and done["attempts"] == 2
            runs = all_runs(client)
            assert [r["id"] for r in runs] == done["run_ids"] and runs[0]["tuning_id"] == done["tuning_id"]
            assert len(client.get(f"/api/tunings/{done['tuning_id']}").json()["history"]) == 61
            assert server.pool_pids() and server.pool_pids() != pids
    finally:
        server.stop()


def test_a_server_stopped_hard_finishes_every_job_after_restart(db_url, tmp_path):
    server = LiveServer(db_url, tmp_path / "first.log", workers=2)
    with server.client() as client:
        tunings = [client.post("/api/jobs", json={"kind": "tune", "spec": {**TUNING, "seed": s}}).json()["id"]
                   for s in (1, 2)]
        sims = [client.post("/api/jobs", json={"kind": "simulate", "scenario": {
            "controller": "bsc_npid", "duration": 2.0, "initial_pose": [0.1 * i, 0, 0]}}).json()["id"]
            for i in range(6)]
        deadline = time.monotonic() + 60
        while client.get("/api/jobs", params={"status": "running"}).json()["total"] < 1:
            assert time.monotonic() < deadline
            time.sleep(0.05)
        before = {s: client.get("/api/jobs", params={"status": s}).json()["total"] for s in ("queued", "running")}
    server.kill_hard()
    assert before["running"] >= 1 and before["queued"] >= 1, before
    restarted = LiveServer(db_url, tmp_path / "second.log", workers=2)
    try:
        with restarted.client() as client:
            jobs = wait_all(client, tunings + sims, timeout=180)
            assert [j["status"] for j in jobs] == ["succeeded"] * len(jobs), [j["error"] for j in jobs]
            assert all(len(j["run_ids"]) == 1 for j in jobs)
            runs = all_runs(client)
            assert sorted(r["id"] for r in runs) == sorted(j["run_ids"][0] for j in jobs)  # none duplicated
            assert len({r["job_id"] for r in runs}) == len(jobs)
    finally:
        restarted.stop()


def test_200_submissions_from_10_clients_all_complete_once(db_url, tmp_path):
    server = LiveServer(db_url, tmp_path / "server.log", workers=1)
    worker = LiveProcess(["worker", "--workers", "1"], db_url, tmp_path / "worker.log")
    deadline = time.monotonic() + 60
    while "worker " not in worker.log():  # its pool is up and its loop claims
        assert time.monotonic() < deadline and worker.process.poll() is None, worker.log()
        time.sleep(0.1)
    statuses: list[int] = []

    def client_submits(client_no: int) -> list[int]:
        ids = []
        with server.client() as client:
            for k in range(20):
                body = {"kind": "simulate", "scenario": {"controller": ("bsc", "bsc_pid", "bsc_npid")[k % 3],
                                                         "duration": 3.0, "initial_pose": [client_no, k, 0.0]}}
                response = client.post("/api/jobs", json=body, headers={"Idempotency-Key": f"c{client_no}-{k}"})
                statuses.append(response.status_code)
                ids.append(response.json()["id"])
                if k == 10:  # a retried request with the same key is the same job
                    again = client.post("/api/jobs", json=body, headers={"Idempotency-Key": f"c{client_no}-{k}"})
                    assert again.json()["id"] == ids[-1]
        return ids

    try:
        with ThreadPoolExecutor(10) as pool:
            submitted = [i for ids in pool.map(client_submits, range(10)) for i in ids]
        assert statuses == [202] * 200
        assert len(set(submitted)) == 200
        with server.client() as client:
            jobs = wait_all(client, submitted, timeout=240)
            assert all(j["status"] == "succeeded" for j in jobs), {j["error"] for j in jobs}
            runs = client.get("/api/runs", params={"limit": 500}).json()
            assert runs["total"] == 200
            assert sorted(r["job_id"] for r in runs["items"]) == sorted(submitted)
            assert len({r["content_hash"] for r in runs["items"]}) == 200
            assert client.get("/api/jobs").json()["total"] == 200
    finally:
        worker.stop()
        server.stop()
    logs = server.log() + worker.log()
    assert "database is locked" not in logs and "Traceback" not in logs, logs[-3000:]
    executed = re.search(r"worker stopped after (\d+) execution", worker.log())
    assert executed and int(executed.group(1)) > 0  # the separate worker took its share of the queue
