"""GET /api/runs/{id}/verdicts says why a run failed, and /api/compare never ranks a diverged run best."""

from __future__ import annotations

import numpy as np
import pytest

from tests.api.conftest import run_job
from wmrlab.core import controllers

# At 50 Hz the thesis's BSC diverges within a third of a second on the linear reference; continuous, it
# tracks.
LINEAR = {"duration": 1.0, "trajectory": {"type": "linear"}}


@pytest.fixture(scope="module")
def runs(client):
    sampled = run_job(client, {"kind": "simulate", "scenario": {**LINEAR, "control": {"rate": 50.0}},
                               "controllers": ["bsc"]})["run_ids"][0]
    continuous = run_job(client, {"kind": "simulate", "scenario": LINEAR,
                                  "controllers": ["bsc"]})["run_ids"][0]
    burger = run_job(client, {"kind": "simulate", "scenario": {**LINEAR, "robot": "turtlebot3_burger"},
                              "controllers": ["bsc"]})["run_ids"][0]
    return {"sampled": sampled, "continuous": continuous, "burger": burger}


def verdicts(client, run_id: int) -> dict[str, str]:
    response = client.get(f"/api/runs/{run_id}/verdicts")
    assert response.status_code == 200, response.text
    return {v["kind"]: v["text"] for v in response.json()["verdicts"]}


def test_a_diverged_50_hz_run_says_when_and_which_gain_is_too_fast_for_its_rate(client, runs):
    run = client.get(f"/api/runs/{runs['sampled']}").json()
    said = verdicts(client, runs["sampled"])
    assert run["diverged"] and said["diverged"].startswith(f"diverged at t = {run['diverged_at']:g} s")
    gains = {g.name: g.default for g in controllers.get("bsc").gains if g.unit == "1/s"}
    fastest = max(gains, key=gains.get)
    assert fastest == "k2" and f"k2·T = {gains['k2'] / 50:.4g}" in said["sample_rate"]
    assert "torque" in said  # its last commands were far beyond Table 3.1's 20.45 N·m


def test_the_reference_faster_than_the_burger_is_said_with_its_speed(client, runs):
    series = client.get(f"/api/runs/{runs['burger']}/timeseries",
                        params={"channels": "x_r,y_r", "full": "true"}).json()
    t, x, y = (np.asarray(series[c]) for c in ("t", "x_r", "y_r"))
    speed = np.max(np.hypot(np.diff(x), np.diff(y)) / np.diff(t))
    assert speed > 0.22  # the Burger's published top speed
    said = verdicts(client, runs["burger"])["top_speed"]
    assert said.startswith(f"the reference moves at up to {speed:.3g} m/s")
    assert "sample_rate" not in verdicts(client, runs["continuous"])  # continuous control has no sample rate


def test_the_compare_view_ranks_the_run_that_tracked(client, runs):
    ids = [runs["sampled"], runs["continuous"]]
    body = client.get("/api/compare", params={"runs": ",".join(map(str, ids))}).json()
    assert all(best in (None, runs["continuous"]) for best in body["best"].values())
    assert body["best"]["rms_epose"] == runs["continuous"]


def test_an_unknown_run_has_no_verdicts(client):
    assert client.get("/api/runs/999999/verdicts").status_code == 404
