from __future__ import annotations

import numpy as np
import pytest

from tests.api.conftest import run_job
from wmrlab.core import simulate
from wmrlab.core.simulate import CHANNELS
from wmrlab.scenario import ScenarioSpec

EIGHT = {"duration": 8.0, "initial_pose": [1.0, 2.0, 1.5708], "trajectory": {"type": "eight"},
         "disturbance": {"amplitude": 0.5, "frequency": 2.0}}


@pytest.fixture(scope="module")
def three(client):
    job = run_job(client, {"kind": "simulate", "scenario": EIGHT, "controllers": ["bsc", "bsc_pid", "bsc_npid"],
                           "tags": ["cmp"], "name": "eight set"})
    return job["run_ids"]


def test_listing_sorts_by_a_metric_and_filters(client, three):
    page = client.get("/api/runs", params={"tag": "cmp", "sort": "rms_epose"}).json()
    values = [r["metrics"]["rms_epose"] for r in page["items"]]
    assert page["total"] == 3 and values == sorted(values)
    desc = client.get("/api/runs", params={"tag": "cmp", "sort": "-itae", "limit": 2}).json()
    assert [r["metrics"]["itae"] for r in desc["items"]] == sorted((r["metrics"]["itae"] for r in page["items"]),
                                                                  reverse=True)[:2]
    only = client.get("/api/runs", params={"controller": "bsc_pid", "trajectory": "eight", "tag": "cmp"}).json()
    assert [r["id"] for r in only["items"]] == [three[1]]
    by_scenario = client.get("/api/runs", params={"scenario_hash": page["items"][0]["scenario_hash"]}).json()
    assert by_scenario["total"] == 3
    assert client.get("/api/runs", params={"job": 10**9}).json()["total"] == 0
    bad = client.get("/api/runs", params={"sort": "password"})
    assert bad.status_code == 422 and bad.json()["detail"][0]["field"] == "sort"


def test_a_run_carries_what_the_dashboard_shows(client, three):
    run = client.get(f"/api/runs/{three[2]}").json()
    assert run["controller"] == "bsc_npid" and run["label"] == "BSC+NPID" and run["trajectory"] == "eight"
    assert run["initial_pose"] == [1.0, 2.0, 1.5708] and run["disturbance_amplitude"] == 0.5
    assert run["tags"] == ["cmp"] and run["name"] == "eight set"
    assert {"e_pose", "tau_r", "v_c"} <= set(run["channels"])


def test_timeseries_full_resolution_is_the_simulation(client, three):
    data = client.get(f"/api/runs/{three[0]}/timeseries", params={"channels": "x,y,e_pose", "full": True}).json()
    direct = simulate(ScenarioSpec.parse({**EIGHT, "controller": "bsc"}).to_setup())
    assert list(data) == ["t", "x", "y", "e_pose"]
    assert np.array_equal(data["t"], direct["t"]) and np.array_equal(data["x"], direct["x"])
    assert np.allclose(data["e_pose"], direct.e_pose, rtol=0, atol=0)


def test_downsampling_keeps_every_channels_extrema_on_one_grid(client, three):
    full = client.get(f"/api/runs/{three[1]}/timeseries", params={"full": True}).json()
    small = client.get(f"/api/runs/{three[1]}/timeseries", params={"channels": "e_x,tau_r,tau_d",
                                                                    "max_points": 300}).json()
    assert len(small["t"]) <= 300 and len(small["t"]) == len(small["e_x"]) == len(small["tau_d"])
    assert small["t"] == sorted(small["t"]) and small["t"][0] == 0.0 and small["t"][-1] == full["t"][-1]
    for channel in ("e_x", "tau_r"):
        assert max(small[channel]) == max(full[channel]) and min(small[channel]) == min(full[channel])
    # every kept sample is the stored sample at its time
    index = {t: i for i, t in enumerate(full["t"])}
    assert all(full["e_x"][index[t]] == v for t, v in zip(small["t"], small["e_x"]))
    tau_d = 0.5 * np.sin(2.0 * np.array(small["t"]))  # τ_d = A sin(ω t)
    assert np.allclose(small["tau_d"], tau_d)
    assert set(full) == set(CHANNELS) | {"e_pose", "tau_d"}


def test_timeseries_rejects_unknown_channels(client, three):
    response = client.get(f"/api/runs/{three[0]}/timeseries", params={"channels": "x,secret"})
    assert response.status_code == 422 and response.json()["detail"][0]["field"] == "channels"
    assert "e_pose" in response.json()["detail"][0]["message"]


def test_compare_marks_the_best_and_its_reduction_of_the_others(client, three):
    table = client.get("/api/compare", params={"runs": ",".join(map(str, three)),
                                               "metrics": "rms_ex,rms_epose,itae"}).json()
    assert [r["id"] for r in table["runs"]] == three and table["metrics"] == ["rms_ex", "rms_epose", "itae"]
    for metric in table["metrics"]:
        values = {r["id"]: r["values"][metric] for r in table["runs"]}
        best = min(values, key=values.get)
        assert table["best"][metric] == best
        for run_id, value in values.items():
            if run_id != best:  # Tables 5.10-5.15: (other - best) / other
                expected = 100 * (value - values[best]) / value
                assert table["improvement"][metric][str(run_id)] == pytest.approx(expected)
        assert str(best) not in table["improvement"][metric]
    assert client.get("/api/compare", params={"runs": f"{three[0]},999999"}).status_code == 404
    assert client.get("/api/compare", params={"runs": "1;drop"}).json()["detail"][0]["field"] == "runs"
    assert client.get("/api/compare", params={"runs": "1", "metrics": "x"}).json()["detail"][0]["field"] == "metrics"


def test_patch_and_delete(client):
    job = run_job(client, {"kind": "simulate", "scenario": {"controller": "bsc", "duration": 0.75}})
    run_id = job["run_ids"][0]
    patched = client.patch(f"/api/runs/{run_id}", json={"name": "<b>mine</b>", "tags": ["a", "b"]}).json()
    assert patched["name"] == "<b>mine</b>" and patched["tags"] == ["a", "b"]
    notes = client.patch(f"/api/runs/{run_id}", json={"notes": "n"}).json()
    assert notes["name"] == "<b>mine</b>" and notes["notes"] == "n"  # fields not given stay
    assert client.patch(f"/api/runs/{run_id}", json={"owner": "x"}).json()["detail"][0]["field"] == "owner"
    assert client.delete(f"/api/runs/{run_id}").status_code == 204
    assert client.get(f"/api/runs/{run_id}").status_code == 404
    assert client.get(f"/api/runs/{run_id}/timeseries").status_code == 404
    assert client.delete(f"/api/runs/{run_id}").status_code == 404
    assert client.patch(f"/api/runs/{run_id}", json={"name": "x"}).status_code == 404
