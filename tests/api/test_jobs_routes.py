from __future__ import annotations

import json

import pytest
from fastapi.testclient import TestClient

from tests.api.conftest import run_job, wait_job
from wmrlab.api import create_app
from wmrlab.core import simulate
from wmrlab.settings import Settings
from wmrlab.scenario import ScenarioSpec
from wmrlab.tuning import TuningSpec
from wmrlab.tuning.spec import MAX_WORK

LINE = {"controller": "bsc", "duration": 2.0, "initial_pose": [0.3, 0.1, 0.2]}


def test_a_submitted_simulation_succeeds_with_its_run(client):
    response = client.post("/api/jobs", json={"kind": "simulate", "scenario": LINE, "name": "first"})
    assert response.status_code == 202 and response.headers["location"] == f"/api/jobs/{response.json()['id']}"
    assert response.json()["status"] in ("queued", "running", "succeeded")
    job = wait_job(client, response.json()["id"])
    assert job["status"] == "succeeded" and job["progress"] == 1.0 and len(job["run_ids"]) == 1
    run = client.get(f"/api/runs/{job['run_ids'][0]}").json()
    direct = simulate(ScenarioSpec.parse(LINE).to_setup()).metrics
    assert run["metrics"]["rms_epose"] == pytest.approx(direct.rms_epose, rel=1e-12)
    assert run["name"] == "first" and run["label"] == "BSC" and run["job_id"] == job["id"]
    assert run["scenario"]["initial_pose"] == [0.3, 0.1, 0.2] and run["gains"]["kx"] == pytest.approx(9.754)
    assert run["provenance"]["wmrlab"] and run["provenance"]["content_hash"] == run["content_hash"]


def test_several_controllers_make_one_run_each(client):
    job = run_job(client, {"kind": "simulate", "scenario": {"duration": 1.0, "trajectory": {"type": "circle"}},
                           "controllers": ["bsc", "bsc_pid", "bsc_npid"], "gains": {"bsc_pid": {"kp1": 10.0}}})
    runs = [client.get(f"/api/runs/{i}").json() for i in job["run_ids"]]
    assert [r["controller"] for r in runs] == ["bsc", "bsc_pid", "bsc_npid"]
    assert runs[1]["gains"]["kp1"] == 10.0 and job["controllers"] == ["bsc", "bsc_pid", "bsc_npid"]


def test_the_same_scenario_returns_the_stored_run_unless_forced(client):
    body = {"kind": "simulate", "scenario": {**LINE, "duration": 1.5}}
    first = run_job(client, body)
    again = client.post("/api/jobs", json=body).json()
    assert again["status"] == "succeeded" and again["run_ids"] == first["run_ids"] == again["reused_run_ids"]
    forced = run_job(client, {**body, "force": True})
    assert forced["run_ids"] != first["run_ids"]


def test_idempotency_key_returns_the_same_job(client):
    body = {"kind": "simulate", "scenario": {**LINE, "duration": 1.25}}
    first = client.post("/api/jobs", json=body, headers={"Idempotency-Key": "abc-1"})
    second = client.post("/api/jobs", json=body, headers={"Idempotency-Key": "abc-1"})
    assert first.json()["id"] == second.json()["id"] and second.headers["idempotent-replayed"] == "true"
    other = client.post("/api/jobs", json={**body, "name": "x"}, headers={"Idempotency-Key": "abc-1"})
    assert other.status_code == 409 and "Idempotency-Key" in other.json()["detail"][0]["message"]


def test_a_reference_that_cannot_be_simulated_is_refused_before_it_is_queued(client):
    before = client.get("/api/jobs").json()["total"]
    response = client.post("/api/jobs", json={"kind": "simulate", "scenario": {
        "controller": "bsc", "duration": 2.0, "trajectory": {"type": "formula", "x": "1/(t-1)", "y": "t"}}})
    assert response.status_code == 422 and response.json()["detail"][0]["field"] == "scenario.trajectory"
    assert client.get("/api/jobs").json()["total"] == before


@pytest.mark.parametrize(("body", "field", "fragment"), [
    ({"kind": "simulate", "scenario": {"controller": "bsc", "trajectory": {"type": "eight", "ax": 1e9}}},
     "scenario.trajectory.ax", "less than or equal to 1000"),
    ({"kind": "simulate", "scenario": {"controller": "bsc", "bogus": 1}}, "scenario.bogus", "unknown field"),
    ({"kind": "simulate", "scenario": {"controller": "lqr"}}, "scenario.controller", "allowed"),
    ({"kind": "simulate", "scenario": {"controller": "bsc", "duration": 3600, "dt": 1e-5}}, "scenario.duration",
     "budget"),
    ({"kind": "simulate", "scenario": {}, "controllers": ["bsc"], "gains": {"bsc": {"kq": 1.0}}}, "gains.bsc.kq",
     "unknown gain"),
    ({"kind": "simulate", "scenario": {"controller": "bsc"}, "controllers": ["bsc", "bsc"]}, "controllers",
     "at most once"),
    ({"kind": "simulate", "scenario": {"controller": "bsc", "trajectory": {"type": "formula", "x": "__import__('os')",
                                                                          "y": "t"}}},
     "scenario.trajectory.x", ""),
    ({"kind": "explode"}, "kind", "allowed: 'simulate', 'tune'"),
    ({"kind": "simulate"}, "scenario", "Field required"),
    ({"kind": "tune", "spec": {"controller": "bsc", "population": 1000, "generations": 1000,
                               "scenario": {"duration": 60}}}, "spec.generations", "budget"),
    ({"kind": "tune", "spec": {"controller": "bsc", "population": -3, "scenario": {}}}, "spec.population", ""),
])
def test_bad_input_names_the_field_value_and_what_is_allowed(client, body, field, fragment):
    response = client.post("/api/jobs", json=body)
    assert response.status_code == 422, response.text
    detail = response.json()["detail"]
    entry = next((e for e in detail if e["field"] == field), None)
    assert entry is not None, detail
    assert fragment in entry["message"] and set(entry) >= {"field", "message"}


def test_nan_and_malformed_json_are_rejected(client):
    nan = client.post("/api/jobs", content=b'{"kind": "simulate", "scenario": {"controller": "bsc", "duration": NaN}}',
                      headers={"content-type": "application/json"})
    assert nan.status_code == 422 and nan.json()["detail"][0]["field"] == "scenario.duration"
    broken = client.post("/api/jobs", content=b'{"kind": ', headers={"content-type": "application/json"})
    assert broken.status_code == 422 and broken.json()["detail"][0]["field"] == "body"


def test_a_body_over_the_limit_is_refused_with_413(client):
    huge = {"kind": "simulate", "scenario": {"controller": "bsc"}, "notes": "x" * 70_000}
    response = client.post("/api/jobs", content=json.dumps(huge).encode(),
                           headers={"content-type": "application/json"})
    assert response.status_code == 413 and response.json()["detail"][0]["field"] == "body"


def test_unknown_ids_are_404_and_cancelling_a_finished_job_is_409(client):
    assert client.get("/api/jobs/999999").status_code == 404
    missing = client.post("/api/jobs/999999/cancel")
    assert missing.status_code == 404 and missing.json()["detail"][0] == {
        "field": "id", "value": 999999, "message": "no job with id 999999"}
    done = run_job(client, {"kind": "simulate", "scenario": {**LINE, "duration": 0.5}})
    conflict = client.post(f"/api/jobs/{done['id']}/cancel")
    assert conflict.status_code == 409 and "succeeded" in conflict.json()["detail"][0]["message"]


def test_a_queued_job_is_cancelled_and_never_starts(queue_only):
    job = queue_only.post("/api/jobs", json={"kind": "simulate", "scenario": LINE}).json()
    assert job["status"] == "queued"
    cancelled = queue_only.post(f"/api/jobs/{job['id']}/cancel")
    assert cancelled.status_code == 202 and cancelled.json()["status"] == "cancelled"
    assert queue_only.post(f"/api/jobs/{job['id']}/cancel").status_code == 409
    listed = queue_only.get("/api/jobs", params={"status": "cancelled", "kind": "simulate"}).json()
    assert [j["id"] for j in listed["items"]] == [job["id"]] and listed["total"] == 1
    assert queue_only.get("/api/jobs", params={"status": "queued"}).json()["total"] == 0


def test_events_stream_a_tuning_and_resume_after_an_id(client):
    spec = {"controller": "bsc", "population": 6, "generations": 3, "seed": 3, "scenario": {"duration": 0.5}}
    job = client.post("/api/jobs", json={"kind": "tune", "spec": spec}).json()
    events = read_events(client, f"/api/jobs/{job['id']}/events")
    kinds = [e["event"] for e in events]
    assert kinds.count("generation") == 4 and kinds[-1] == "end"
    generations = [e["data"] for e in events if e["event"] == "generation"]
    assert [g["generation"] for g in generations] == [0, 1, 2, 3]
    assert all(g["best"] <= g["mean"] <= g["worst"] and set(g["best_gains"]) == {"kx", "ky", "kth", "k1", "k2"}
               for g in generations)
    ids = [int(e["id"]) for e in events]
    assert ids == sorted(ids)
    resumed = read_events(client, f"/api/jobs/{job['id']}/events", headers={"Last-Event-ID": str(ids[-3])})
    assert [int(e["id"]) for e in resumed] == ids[-2:]
    done = client.get(f"/api/jobs/{job['id']}").json()
    tuning = client.get(f"/api/tunings/{done['tuning_id']}").json()
    assert [g["generation"] for g in tuning["history"]] == [0, 1, 2, 3]
    # the stored history is the streamed one, every field (the diverged count too)
    assert tuning["history"] == [{k: v for k, v in g.items() if k not in ("job_id", "tuning_id")}
                                 for g in generations]
    assert all(isinstance(g["diverged"], int) for g in tuning["history"])
    assert tuning["best_objective"] == min(g["best"] for g in generations)
    assert client.get("/api/tunings/999999").status_code == 404


def read_events(client, url: str, headers=None) -> list[dict]:
    events, current = [], {}
    with client.stream("GET", url, headers=headers or {}) as response:
        assert response.status_code == 200
        for line in response.iter_lines():
            if not line:
                if current.get("event"):
                    events.append(current)
                    if current["event"] == "end":
                        break
                current = {}
                continue
            key, _, value = line.partition(":")
            value = value.strip()
            current[key] = json.loads(value) if key == "data" else value
    return events


@pytest.mark.parametrize("api_backend", ["sqlite"])
def test_the_tuning_budget_is_the_services_setting(monkeypatch, tmp_path, api_backend):
    """WMRLAB_MAX_TUNING_WORK sets the limit a tune job is admitted under, above or below the default."""
    spec = {"controller": "bsc", "population": 100, "generations": 99, "scenario": {"duration": 1000.0}}
    work = TuningSpec.parse(spec, max_work=None).work()
    assert MAX_WORK < work < 2 * MAX_WORK  # refused by the default budget
    for budget, admitted in ((2 * MAX_WORK, True), (work - 1, False)):
        monkeypatch.setenv("WMRLAB_MAX_TUNING_WORK", str(budget))
        settings = Settings(database_url=f"sqlite:///{tmp_path / f'{budget}.sqlite'}", workers=0,
                            allowed_hosts="testserver")
        assert settings.max_tuning_work == budget
        with TestClient(create_app(settings, dispatch=False)) as client:
            response = client.post("/api/jobs", json={"kind": "tune", "spec": spec})
        if admitted:
            assert response.status_code == 202, response.text
        else:
            assert response.status_code == 422
            (error,) = response.json()["detail"]
            assert error["field"] == "spec.generations" and f"budget of {int(budget):,}" in error["message"]
    monkeypatch.delenv("WMRLAB_MAX_TUNING_WORK")
    assert Settings().max_tuning_work == MAX_WORK
