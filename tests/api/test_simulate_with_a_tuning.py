"""A simulate job that names a stored tuning: its controller and best gains on another scenario, its runs
labelled with the tuning (never "custom gains", also when an identical run stored without it is reused); a
tuning that is not stored, or a request that also chooses the controllers or gains, is refused naming the
field."""

from __future__ import annotations

import pytest

from tests.api.conftest import run_job

TUNE = {"controller": "bsc", "population": 4, "generations": 1, "seed": 3,
        "scenario": {"duration": 0.5, "trajectory": {"type": "linear"}}}
CIRCLE = {"duration": 0.5, "trajectory": {"type": "circle", "radius": 1.0, "omega": 0.2}}


@pytest.fixture(scope="module")
def tuning(client):
    job = run_job(client, {"kind": "tune", "spec": TUNE})
    return client.get(f"/api/tunings/{job['tuning_id']}").json()


def test_the_tunings_gains_run_on_another_scenario_labelled_with_it(client, tuning):
    job = run_job(client, {"kind": "simulate", "scenario": CIRCLE, "tuning": tuning["id"]})
    run = client.get(f"/api/runs/{job['run_ids'][0]}").json()
    assert run["controller"] == tuning["controller"] and run["gains"] == tuning["best_gains"]
    assert run["tuning_id"] == tuning["id"] and run["scenario"]["trajectory"]["type"] == "circle"
    thesis = run_job(client, {"kind": "simulate", "scenario": CIRCLE, "controllers": ["bsc"]})["run_ids"][0]
    compared = client.get("/api/compare", params={"runs": f"{run['id']},{thesis}"}).json()
    gains = next(d for d in compared["differences"] if d["field"] == "gains")["values"]
    assert gains == {str(run["id"]): f"tuned, tuning {tuning['id']}", str(thesis): "thesis gains"}


@pytest.mark.parametrize("extra, field", [({"tuning": 10**9}, "tuning"),
                                          ({"controllers": ["bsc_pid"]}, "controllers"),
                                          ({"gains": {"bsc": {"kx": 1.0}}}, "gains")])
def test_what_the_tuning_decides_is_not_asked_twice(client, tuning, extra, field):
    body = {"kind": "simulate", "scenario": CIRCLE, "tuning": tuning["id"], **extra}
    response = client.post("/api/jobs", json=body)
    assert response.status_code == 422, response.text
    assert [e["field"] for e in response.json()["detail"]] == [field]


def test_a_stored_run_with_the_tunings_gains_is_reused_and_labelled_with_the_tuning(client, tuning):
    scenario = {**CIRCLE, "trajectory": {**CIRCLE["trajectory"], "radius": 1.5}}
    custom = run_job(client, {"kind": "simulate", "scenario": scenario, "controllers": [tuning["controller"]],
                              "gains": {tuning["controller"]: tuning["best_gains"]}})["run_ids"][0]
    assert client.get(f"/api/runs/{custom}").json()["tuning_id"] is None  # typed in: custom gains
    job = run_job(client, {"kind": "simulate", "scenario": scenario, "tuning": tuning["id"]})
    assert job["run_ids"] == [custom] and job["reused_run_ids"] == [custom]  # nothing simulated twice
    run = client.get(f"/api/runs/{custom}").json()
    assert run["tuning_id"] == tuning["id"] and run["gains"] == tuning["best_gains"]
    thesis = run_job(client, {"kind": "simulate", "scenario": scenario, "controllers": ["bsc"]})["run_ids"][0]
    compared = client.get("/api/compare", params={"runs": f"{custom},{thesis}"}).json()
    gains = next(d for d in compared["differences"] if d["field"] == "gains")["values"]
    assert gains == {str(custom): f"tuned, tuning {tuning['id']}", str(thesis): "thesis gains"}
