"""Validation in MuJoCo through the service: a tuning spec's [validate] runs after the tuning, the button's
POST /api/tunings/{id}/validate as a `validate` job; both store per set both objectives and their ratio, and the
rank correlation, in the tuning's result."""

from __future__ import annotations

import pytest

from tests.api.conftest import api_backend, client, wait_job  # noqa: F401  (the service fixtures)

SCENARIO = {"robot": "turtlebot3_burger", "duration": 1.0, "control": {"rate": 30.0},
            "trajectory": {"type": "circle", "radius": 0.5, "omega": 0.2}}
TUNE = {"controller": "bsc", "population": 4, "generations": 3, "seed": 5, "objective": "rms_epose",
        "scenario": SCENARIO, "validate": {"engine": "mujoco", "top": 3}}


def _finished(client, response) -> dict:  # noqa: F811
    assert response.status_code == 202, response.text
    job = wait_job(client, response.json()["id"], timeout=120.0)
    assert job["status"] == "succeeded", job
    return job


@pytest.fixture(scope="module")
def tuning(client):  # noqa: F811
    job = _finished(client, client.post("/api/jobs", json={"kind": "tune", "spec": TUNE}))
    return client.get(f"/api/tunings/{job['tuning_id']}").json()


def _check(validation: dict, top: int) -> None:
    assert validation["engine"] == "mujoco" and validation["objective"] == "rms_epose"
    assert 2 <= len(validation["sets"]) <= top
    for entry in validation["sets"]:
        assert entry["mujoco"] > 0 and entry["wmrlab"] > 0
        assert entry["ratio"] == pytest.approx(entry["mujoco"] / entry["wmrlab"])
        assert entry["wmrlab"] == pytest.approx(entry["found"], rel=1e-9)  # the objective the tuning found
    assert "spearman" in validation


def test_a_spec_with_validate_stores_the_validation_with_the_tuning(tuning):
    _check(tuning["result"]["validation"], 3)


def test_the_validate_button_runs_a_validate_job_into_the_tunings_result(client, tuning):  # noqa: F811
    job = _finished(client, client.post(f"/api/tunings/{tuning['id']}/validate", json={"top": 2}))
    assert job["kind"] == "validate" and job["tuning_id"] == tuning["id"]
    validation = client.get(f"/api/tunings/{tuning['id']}").json()["result"]["validation"]
    _check(validation, 2)
    assert len(validation["sets"]) == 2


def test_a_bad_request_is_refused_naming_what(client, tuning):  # noqa: F811
    assert client.post("/api/tunings/999999/validate").status_code == 404
    response = client.post(f"/api/tunings/{tuning['id']}/validate", json={"top": 1})
    assert response.status_code == 422 and "top" in response.text
