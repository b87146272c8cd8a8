"""The service with its jobs on a Dask LocalCluster (real worker processes), on SQLite and PostgreSQL: the API as
usual, a server stopped hard with jobs on the cluster and started again, and `wmrlab worker` processes (one on
the local pool, one on the cluster) sharing one queue."""

from __future__ import annotations

import re
import time

import pytest
from fastapi.testclient import TestClient

from tests.api.conftest import api_settings, run_job
from tests.api.live import LiveProcess, LiveServer, wait_all
from tests.api.test_jobs_routes import read_events
from tests.cluster import executor_url
from tests.databases import backend_params, fresh_database
from wmrlab.api import create_app
from wmrlab.core import simulate
from wmrlab.scenario import ScenarioSpec

pytestmark = pytest.mark.dask

TUNING = {"controller": "bsc", "population": 20, "generations": 60, "seed": 5, "scenario": {"duration": 2.0}}


@pytest.fixture(params=backend_params())
def db_url(request, tmp_path) -> str:
    with fresh_database(request.param, tmp_path, migrated=False) as url:
        yield url


def test_the_api_runs_its_jobs_on_the_cluster(db_url, cluster):
    settings = api_settings(db_url, executor=executor_url(cluster, batch_rows=8, chunk_rows=4))
    with TestClient(create_app(settings)) as client:
        health = client.get("/api/health").json()
        assert health["executor"].startswith(f"Dask cluster at {cluster.scheduler_address}")
        scenario = {"controller": "bsc_pid", "duration": 1.5, "initial_pose": [0.2, -0.1, 0.0]}
        job = run_job(client, {"kind": "simulate", "scenario": scenario})
        assert job["status"] == "succeeded"
        run = client.get(f"/api/runs/{job['run_ids'][0]}").json()
        assert run["metrics"]["itae"] == simulate(ScenarioSpec.parse(scenario).to_setup()).metrics.itae
        spec = {"controller": "bsc", "population": 10, "generations": 2, "seed": 4, "scenario": {"duration": 0.5}}
        tune = client.post("/api/jobs", json={"kind": "tune", "spec": spec}).json()
        events = read_events(client, f"/api/jobs/{tune['id']}/events")
        assert [e["data"]["generation"] for e in events if e["event"] == "generation"] == [0, 1, 2]
        assert events[-1]["data"]["status"] == "succeeded"


def running_total(client) -> int:
    return client.get("/api/jobs", params={"status": "running"}).json()["total"]


def test_a_server_stopped_hard_with_jobs_on_the_cluster_finishes_them_after_restart(db_url, tmp_path, cluster):
    env = {"WMRLAB_EXECUTOR": executor_url(cluster, batch_rows=10, chunk_rows=5)}
    server = LiveServer(db_url, tmp_path / "first.log", env=env)
    with server.client() as client:
        tunings = [client.post("/api/jobs", json={"kind": "tune", "spec": {**TUNING, "seed": s}}).json()["id"]
                   for s in (1, 2)]
        sims = [client.post("/api/jobs", json={"kind": "simulate", "scenario": {
            "controller": "bsc_npid", "duration": 2.0, "initial_pose": [0.1 * i, 0, 0]}}).json()["id"]
            for i in range(6)]
        deadline = time.monotonic() + 60
        while running_total(client) < 2:
            assert time.monotonic() < deadline, server.log()
            time.sleep(0.05)
        before = {s: client.get("/api/jobs", params={"status": s}).json()["total"] for s in ("queued", "running")}
    server.kill_hard()  # its tasks go on computing on the workers, under leases nobody renews
    assert before["running"] >= 2 and before["queued"] >= 1, before
    restarted = LiveServer(db_url, tmp_path / "second.log", env=env)
    try:
        with restarted.client() as client:
            jobs = wait_all(client, tunings + sims, timeout=180)
            assert [j["status"] for j in jobs] == ["succeeded"] * len(jobs), [j["error"] for j in jobs]
            assert all(len(j["run_ids"]) == 1 for j in jobs)
            runs = client.get("/api/runs", params={"limit": 500}).json()["items"]
            assert sorted(r["id"] for r in runs) == sorted(j["run_ids"][0] for j in jobs)  # none duplicated
            assert len({r["job_id"] for r in runs}) == len(jobs)
            for job in jobs[:2]:
                history = client.get(f"/api/tunings/{job['tuning_id']}").json()["history"]
                assert [g["generation"] for g in history] == list(range(61))
    finally:
        restarted.stop()


def start_worker(args: list[str], db_url: str, log, env=None) -> LiveProcess:
    worker = LiveProcess(["worker", *args], db_url, log, env)
    deadline = time.monotonic() + 60
    while "worker " not in worker.log():  # its executor is up and its loop claims
        assert time.monotonic() < deadline and worker.process.poll() is None, worker.log()
        time.sleep(0.1)
    return worker


def test_worker_processes_on_the_pool_and_on_the_cluster_share_one_queue(db_url, tmp_path, cluster):
    server = LiveServer(db_url, tmp_path / "server.log", workers=0)  # the API only
    pooled = start_worker(["--workers", "1"], db_url, tmp_path / "pooled.log")
    clustered = start_worker(["--executor", executor_url(cluster)], db_url, tmp_path / "clustered.log")
    try:
        with server.client() as client:
            ids = [client.post("/api/jobs", json={"kind": "simulate", "scenario": {
                "controller": ("bsc", "bsc_pid", "bsc_npid")[k % 3], "duration": 2.0,
                "initial_pose": [0.05 * k, 0, 0]}}).json()["id"] for k in range(40)]
            jobs = wait_all(client, ids, timeout=180)
            assert all(j["status"] == "succeeded" and j["attempts"] == 1 for j in jobs), {j["error"] for j in jobs}
            runs = client.get("/api/runs", params={"limit": 500}).json()
            assert runs["total"] == 40 and sorted(r["job_id"] for r in runs["items"]) == sorted(ids)
    finally:
        pooled.stop()
        clustered.stop()
        server.stop()
    counts = [int(re.search(r"worker stopped after (\d+) execution", w.log()).group(1)) for w in (pooled, clustered)]
    assert sum(counts) == 40 and min(counts) > 0, counts  # each took a share, none ran a job twice
    logs = pooled.log() + clustered.log() + server.log()
    assert "Traceback" not in logs and "database is locked" not in logs, logs[-3000:]
