"""The jobs, tunings and campaigns indexes, and deleting a job, a tuning or a campaign: GET …/deletion says
what goes and what stays, DELETE does exactly that in one transaction; only admin tokens may delete."""

from __future__ import annotations

import pytest
from fastapi.testclient import TestClient

from tests.api.conftest import api_settings, run_job, wait_job
from tests.databases import fresh_database
from wmrlab.api import create_app
from wmrlab.db import Database
from wmrlab.db.repositories.tokens import TokenStore

SCENARIO = {"duration": 0.5, "trajectory": {"type": "linear"}}
TUNE = {"kind": "tune", "spec": {"controller": "bsc", "population": 4, "generations": 2, "seed": 5,
                                 "scenario": {"duration": 0.5, "trajectory": {"type": "linear"}}}}
CAMPAIGN = {"name": "to delete", "base": {"duration": 0.5}, "seed": 3, "worst_runs": 1,
            "vary": {"disturbance": {"amplitude": {"linspace": [0, 4, 2]}}}}


def simulate(client, name: str, controllers=("bsc", "bsc_pid")) -> dict:
    job = run_job(client, {"kind": "simulate", "scenario": {**SCENARIO, "name": name}, "controllers": list(controllers),
                           "force": True})
    assert job["status"] == "succeeded", job
    return job


def parts(plan: dict, side: str) -> dict[str, int]:
    return {p["what"]: p["count"] for p in plan[side]}


def test_the_jobs_index_pages_with_kind_and_state(client):
    made = [simulate(client, f"index {i}")["id"] for i in range(3)]
    first = client.get("/api/jobs", params={"limit": 2}).json()
    second = client.get("/api/jobs", params={"limit": 2, "offset": 2}).json()
    assert first["total"] == second["total"] >= 3
    assert [j["id"] for j in first["items"]] == sorted(made, reverse=True)[:2]  # newest first
    assert second["items"][0]["id"] == min(made)
    assert all(j["kind"] == "simulate" and j["status"] == "succeeded" for j in first["items"])


def test_deleting_a_job_keeps_its_runs_unless_asked(client):
    job = simulate(client, "job delete keeps")
    plan = client.get(f"/api/jobs/{job['id']}/deletion").json()
    assert parts(plan, "removes") == {"jobs": 1, "job events": parts(plan, "removes")["job events"]}
    assert parts(plan, "removes")["job events"] >= 3  # queued, running, succeeded, end
    assert parts(plan, "keeps") == {"runs": 2} and "no longer linked" in plan["summary"]
    assert client.delete(f"/api/jobs/{job['id']}").json() == plan
    assert client.get(f"/api/jobs/{job['id']}").status_code == 404
    for run_id in job["run_ids"]:
        run = client.get(f"/api/runs/{run_id}").json()
        assert run["id"] == run_id and run["job_id"] is None

    other = simulate(client, "job delete removes")
    plan = client.get(f"/api/jobs/{other['id']}/deletion", params={"with_runs": True}).json()
    assert parts(plan, "removes")["runs"] == 2 and parts(plan, "removes")["time series"] == 2
    assert parts(plan, "keeps") == {}
    client.delete(f"/api/jobs/{other['id']}", params={"with_runs": True})
    assert all(client.get(f"/api/runs/{r}").status_code == 404 for r in other["run_ids"])
    assert client.delete(f"/api/jobs/{other['id']}").status_code == 404


def test_a_tuning_is_listed_and_deleted_with_its_history_its_job_kept(client):
    job = run_job(client, TUNE)
    assert job["status"] == "succeeded", job
    page = client.get("/api/tunings").json()
    (brief,) = [t for t in page["items"] if t["id"] == job["tuning_id"]]
    assert page["total"] >= 1 and "history" not in brief
    history = client.get(f"/api/tunings/{job['tuning_id']}").json()["history"]
    assert (brief["job_id"], brief["status"], brief["controller"], brief["optimizer"], brief["generations"]) == (
        job["id"], "succeeded", "bsc", "ga", len(history))
    tuned = client.get("/api/runs", params={"tuning": job["tuning_id"]}).json()
    assert brief["runs"] == tuned["total"] >= 1
    plan = client.get(f"/api/tunings/{job['tuning_id']}/deletion").json()
    assert parts(plan, "removes") == {"tunings": 1, "tuning generations": len(history)}
    assert parts(plan, "keeps") == {"jobs": 1, "runs": tuned["total"]}
    client.delete(f"/api/tunings/{job['tuning_id']}")
    assert client.get(f"/api/tunings/{job['tuning_id']}").status_code == 404
    assert client.get(f"/api/jobs/{job['id']}").status_code == 200
    for run in tuned["items"]:
        assert client.get(f"/api/runs/{run['id']}").json()["tuning_id"] is None


def test_deleting_a_campaign_removes_its_job_and_samples(client):
    submitted = client.post("/api/campaigns", json={"spec": CAMPAIGN})
    assert submitted.status_code == 202, submitted.text
    campaign_id, job_id = submitted.json()["campaign_id"], submitted.json()["job"]["id"]
    assert wait_job(client, job_id)["status"] == "succeeded"
    (brief,) = [c for c in client.get("/api/campaigns").json()["items"] if c["id"] == campaign_id]
    assert (brief["kind"], brief["status"], brief["job_id"]) == ("sweep", "succeeded", job_id)
    plan = client.get(f"/api/campaigns/{campaign_id}/deletion", params={"with_runs": True}).json()
    removed = parts(plan, "removes")
    worst = client.get("/api/runs", params={"tag": f"campaign-{campaign_id}"}).json()["total"]
    samples = client.get(f"/api/campaigns/{campaign_id}/samples").json()["total"]
    assert worst >= 1 and samples >= 2
    assert removed == {"campaigns": 1, "campaign samples": samples, "jobs": 1, "job events": removed["job events"],
                       "runs": worst, "time series": worst}
    client.delete(f"/api/campaigns/{campaign_id}", params={"with_runs": True})
    assert client.get(f"/api/campaigns/{campaign_id}").status_code == 404
    assert client.get(f"/api/jobs/{job_id}").status_code == 404
    assert client.get("/api/runs", params={"tag": f"campaign-{campaign_id}"}).json()["total"] == 0
    assert campaign_id not in [c["id"] for c in client.get("/api/campaigns").json()["items"]]


def test_a_job_still_queued_is_not_deleted(queue_only):
    job = queue_only.post("/api/jobs", json={"kind": "simulate", "scenario": {**SCENARIO, "controller": "bsc"}}).json()
    refused = queue_only.delete(f"/api/jobs/{job['id']}")
    assert refused.status_code == 409 and "cancel job" in refused.json()["detail"][0]["message"]
    assert queue_only.get(f"/api/jobs/{job['id']}/deletion").status_code == 409
    assert queue_only.get(f"/api/jobs/{job['id']}").json()["status"] == "queued"


@pytest.fixture(scope="module")
def scoped(tmp_path_factory):
    """A service that requires tokens, and a write and an admin token's headers."""
    with fresh_database("sqlite", tmp_path_factory.mktemp("scopes")) as url:
        database = Database(url)
        tokens = TokenStore(database)
        headers = {scope: {"Authorization": f"Bearer {tokens.create(f'{scope}-token', scope)[1]}"}
                   for scope in ("write", "admin")}
        database.dispose()
        with TestClient(create_app(api_settings(url, auth="required")), headers=headers["write"]) as client:
            yield client, headers


def test_bulk_tag_needs_write_and_every_delete_admin(scoped):
    client, headers = scoped
    job = run_job(client, {"kind": "simulate", "scenario": {**SCENARIO, "controller": "bsc"}}, headers=headers["write"])
    run_id = job["run_ids"][0]
    tagged = client.post("/api/runs/tags", json={"ids": [run_id], "add": ["scoped"]}, headers=headers["write"])
    assert tagged.status_code == 200
    for path in (f"/api/runs?ids={run_id}", f"/api/jobs/{job['id']}", "/api/tunings/1", "/api/campaigns/1"):
        refused = client.delete(path, headers=headers["write"])
        assert refused.status_code == 403 and "needs admin" in refused.json()["detail"][0]["message"], path
    assert client.get(f"/api/runs/deletion?ids={run_id}", headers=headers["write"]).status_code == 200
    assert client.delete(f"/api/runs?ids={run_id}", headers=headers["admin"]).status_code == 200
    assert client.get(f"/api/runs/{run_id}", headers=headers["write"]).status_code == 404
