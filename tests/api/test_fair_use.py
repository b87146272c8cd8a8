"""Fair use: a submission rate and a queue cap per client (429 with Retry-After), a series size budget stated
at submission, and a wall-time limit per job."""

from __future__ import annotations

import pytest
from fastapi.testclient import TestClient

from tests.api.conftest import api_settings, wait_job
from tests.databases import fresh_database
from wmrlab.api import create_app
from wmrlab.db import Database
from wmrlab.db.repositories.tokens import TokenStore


def simulation(i: int) -> dict:
    return {"kind": "simulate", "scenario": {"controller": "bsc", "duration": 0.1, "initial_pose": [i, 0, 0]}}


@pytest.fixture
def two_clients(tmp_path):
    """A service that queues only (nothing runs), tokens required; (make the app, secrets of alice and bob)."""
    with fresh_database("sqlite", tmp_path) as url:
        database = Database(url)
        secrets = {name: TokenStore(database).create(name, "write")[1] for name in ("alice", "bob")}
        database.dispose()

        def app(**limits):
            return TestClient(create_app(api_settings(url, auth="required", **limits), dispatch=False))
        yield app, {name: {"Authorization": f"Bearer {s}"} for name, s in secrets.items()}


def test_submissions_beyond_the_rate_are_429_with_retry_after_for_that_client_only(two_clients):
    app, headers = two_clients
    with app(submissions_per_minute=3) as client:
        statuses = [client.post("/api/jobs", json=simulation(i), headers=headers["alice"]).status_code
                    for i in range(4)]
        assert statuses == [202, 202, 202, 429]
        refused = client.post("/api/jobs", json=simulation(9), headers=headers["alice"])
        assert int(refused.headers["retry-after"]) >= 1
        (error,) = refused.json()["detail"]
        assert error["field"] == "client" and error["value"] == "token:alice" and "a minute" in error["message"]
        assert client.post("/api/jobs", json=simulation(5), headers=headers["bob"]).status_code == 202


def test_a_client_with_its_queue_full_is_refused_and_another_is_not(two_clients):
    app, headers = two_clients
    with app(max_queued_per_client=2) as client:
        assert [client.post("/api/jobs", json=simulation(i), headers=headers["alice"]).status_code
                for i in range(3)] == [202, 202, 429]
        campaign = client.post("/api/campaigns", headers=headers["alice"],
                               json={"spec": {"base": {"duration": 0.1}, "samples": 2}})
        assert campaign.status_code == 429 and "queued" in campaign.json()["detail"][0]["message"]
        assert client.post("/api/jobs", json=simulation(7), headers=headers["bob"]).status_code == 202
        jobs = client.get("/api/jobs", headers=headers["bob"]).json()
        assert jobs["total"] == 3


def test_a_run_whose_series_would_exceed_the_budget_is_refused_with_the_figure(two_clients):
    app, headers = two_clients
    with app(max_series_samples=1001) as client:
        long = {"kind": "simulate", "scenario": {"controller": "bsc", "duration": 2.0}}
        (error,) = client.post("/api/jobs", json=long, headers=headers["bob"]).json()["detail"]
        assert error["field"] == "scenario.duration" and "2,001 samples" in error["message"]
        assert "1,001" in error["message"] and "WMRLAB_MAX_SERIES_SAMPLES" in error["message"]
        tuning = {"kind": "tune", "spec": {"controller": "bsc", "population": 4, "generations": 1,
                                           "scenario": {"duration": 2.0}}}
        assert client.post("/api/jobs", json=tuning, headers=headers["bob"]).json()["detail"][0]["field"] == \
            "spec.scenario"
        assert client.post("/api/jobs", json=simulation(0), headers=headers["bob"]).status_code == 202
        # a campaign's worst runs are stored runs too; its samples alone store no series
        campaign = {"base": {"duration": 2.0}, "samples": 2, "worst_runs": 1,
                    "vary": {"initial_pose": {"y": {"uniform": [-0.5, 0.5]}}}}
        (error,) = client.post("/api/campaigns", json={"spec": campaign}, headers=headers["bob"]).json()["detail"]
        assert error["field"] == "spec.base.duration" and "2,001 samples" in error["message"]
        assert "1,001" in error["message"] and "worst_runs = 0" in error["message"]
        assert client.post("/api/campaigns", json={"spec": {**campaign, "worst_runs": 0}},
                           headers=headers["bob"]).status_code == 202


def test_a_job_beyond_the_wall_time_limit_fails_saying_so(tmp_path):
    with fresh_database("sqlite", tmp_path) as url:
        with TestClient(create_app(api_settings(url, max_job_seconds=1.0))) as client:
            job = client.post("/api/jobs", json={"kind": "tune", "spec": {
                "controller": "bsc", "population": 30, "generations": 400, "scenario": {"duration": 3.0}}}).json()
            done = wait_job(client, job["id"], timeout=60)
    assert done["status"] == "failed" and "wall-time limit of 1 s" in done["error"]
    assert done["tuning_id"] is None or done["run_ids"] == []
