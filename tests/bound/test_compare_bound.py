"""GET /api/compare/bound: each compared run's physical bound from its stored scenario, beside its RMS e_pose."""

from __future__ import annotations

import pytest

from tests.api.conftest import api_backend, client, run_job  # noqa: F401 (the service fixtures)
from wmrlab.core.physical_bound import physical_bound
from wmrlab.scenario import ScenarioSpec

LIMITED = {"duration": 2.0, "robot": {"torque_limit": 20.45}}


@pytest.fixture(scope="module")
def pair(client):
    ids = []
    for scenario in (LIMITED, {"duration": 2.0}):
        job = run_job(client, {"kind": "simulate", "scenario": scenario, "controllers": ["bsc"]})
        assert job["status"] == "succeeded", job
        ids.append(job["run_ids"][0])
    return tuple(ids)


def test_a_run_under_a_torque_limit_gets_its_bound_and_ratio(client, pair):
    limited, free = pair
    body = client.get("/api/compare/bound", params={"runs": f"{limited},{free}"}).json()
    rows = {r["id"]: r for r in body["runs"]}
    expected = physical_bound(ScenarioSpec.parse({**LIMITED, "controller": "bsc"}).to_setup()).rms_epose
    row = rows[limited]
    assert row["bound"]["rms_epose"] == pytest.approx(expected, rel=1e-12) and expected > 0
    rms = client.get(f"/api/runs/{limited}").json()["metrics"]["rms_epose"]
    assert row["rms_epose"] == rms and row["ratio"] == pytest.approx(rms / expected) and row["ratio"] > 1
    assert row["text"].startswith(f"bound ≥ {expected:.3f} m; this run is ")
    assert rows[free]["bound"]["rms_epose"] is None and rows[free]["ratio"] is None
    assert "not limited" in rows[free]["bound"]["reason"]


def test_bad_or_missing_run_ids_are_refused(client, pair):
    assert client.get("/api/compare/bound", params={"runs": "x"}).status_code == 422
    assert client.get("/api/compare/bound", params={"runs": str(max(pair) + 1000)}).status_code == 404
