"""Runs with the realism layers through the service: their channels and metrics stored, served and compared."""

from __future__ import annotations

import numpy as np
import pytest

from tests.api.conftest import wait_job
from wmrlab.core import simulate
from wmrlab.scenario import ScenarioSpec

MACHINE = {"duration": 2.0, "trajectory": {"type": "linear", "vx": 0.3, "vy": 0.4}, "robot": "thesis",
           "control": {"rate": 100.0, "delay": 1}, "actuator": {"type": "dc_motor"},
           "sensors": {"encoder_ticks": 4096}}


@pytest.fixture(scope="module")
def pair(client):
    ids = []
    for body in ({"kind": "simulate", "scenario": MACHINE, "controllers": ["bsc_npid"], "tags": ["machine"]},
                 {"kind": "simulate", "scenario": {"duration": 2.0}, "controllers": ["bsc_npid"]}):
        response = client.post("/api/jobs", json=body)
        assert response.status_code == 202, response.text
        ids.append(wait_job(client, response.json()["id"], timeout=600.0)["run_ids"][0])
    return tuple(ids)


def test_a_realistic_run_serves_its_currents_voltages_and_measured_velocities(client, pair):
    machine, thesis = pair
    run = client.get(f"/api/runs/{machine}").json()
    assert {"i_r", "u_l", "v_m", "tau_c_r"} <= set(run["channels"])
    assert "i_r" not in client.get(f"/api/runs/{thesis}").json()["channels"]
    direct = simulate(ScenarioSpec.parse({**MACHINE, "controller": "bsc_npid"}).to_setup())
    data = client.get(f"/api/runs/{machine}/timeseries", params={"channels": "i_r,u_r,v_m", "full": True}).json()
    for channel in ("i_r", "u_r", "v_m"):
        assert np.array_equal(data[channel], direct[channel])
    assert run["metrics"]["peak_current"] == direct.metrics.peak_current
    assert run["metrics"]["electrical_energy"] == direct.metrics.electrical_energy


def test_compare_lists_the_realism_metrics_when_a_run_has_them(client, pair):
    table = client.get("/api/compare", params={"runs": ",".join(map(str, pair))}).json()
    assert {"peak_current", "peak_voltage", "electrical_energy", "current_limit_time"} <= set(table["metrics"])
    values = {r["id"]: r["values"]["peak_current"] for r in table["runs"]}
    assert values[pair[1]] is None and values[pair[0]] > 0
    thesis_only = client.get("/api/compare", params={"runs": str(pair[1])}).json()
    assert "peak_current" not in thesis_only["metrics"]
    listing = client.get("/api/runs", params={"tag": "machine", "sort": "-peak_current"})
    assert listing.status_code == 200 and listing.json()["items"][0]["id"] == pair[0]
