"""No run of the torque-limit campaign (the thesis's three controllers, their GA gains, τ_max from 20.45 N·m
to 1000 N·m) goes below the physical bound of its own scenario."""

from __future__ import annotations

from wmrlab.campaigns import load_campaign
from wmrlab.campaigns.runner import run_campaign
from wmrlab.core.physical_bound import physical_bound
from wmrlab.paths import experiments_dir
from wmrlab.scenario import ScenarioSpec


def test_every_run_of_the_torque_limit_campaign_is_above_its_bound():
    result = run_campaign(load_campaign(experiments_dir() / "campaigns" / "torque-limit-linear.toml"))
    checked = 0
    for row in result.arrays.rows():
        metrics = row["metrics"]
        if metrics["diverged"]:
            continue
        bound = physical_bound(ScenarioSpec.parse(result.scenario(row["sample"], row["slot"])).to_setup())
        assert bound.applies and metrics["rms_epose"] >= bound.rms_epose, (row["label"], row["parameters"])
        checked += 1
    assert checked >= 24
