"""A run's provenance records the step its sampled controller ran at, and whether it is wmrlab's choice (the
largest step <= 1 ms that divides 1/rate) or one the scenario set."""

from __future__ import annotations

from tests.api.conftest import run_job
from wmrlab.core.control_rate import step_for


def test_a_runs_provenance_records_the_step_chosen_for_its_rate(client):
    scenario = {"duration": 0.2, "trajectory": {"type": "linear"}, "control": {"rate": 30.0}}
    run_id = run_job(client, {"kind": "simulate", "scenario": scenario, "controllers": ["bsc"]})["run_ids"][0]
    step = client.get(f"/api/runs/{run_id}").json()["provenance"]["step"]
    assert step == {"dt": step_for(30.0), "steps_per_sample": 34, "chosen": True}  # 1/30 s = 34 × 1/1020 s
    set_dt = {**scenario, "dt": 1 / 30 / 40}
    run_id = run_job(client, {"kind": "simulate", "scenario": set_dt, "controllers": ["bsc"]})["run_ids"][0]
    step = client.get(f"/api/runs/{run_id}").json()["provenance"]["step"]
    assert step["steps_per_sample"] == 40 and step["chosen"] is False
