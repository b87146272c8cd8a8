"""Running campaigns: each row is the simulation of its sample's scenario, progress, cancellation, determinism."""

from __future__ import annotations

import json

import numpy as np
import pytest

from wmrlab.campaigns import CampaignSpec, run_campaign
from wmrlab.core import simulate
from wmrlab.scenario import ScenarioSpec

MONTE_CARLO = {
    "name": "small Monte Carlo", "base": {"duration": 1.0, "trajectory": {"type": "eight"}}, "samples": 8, "seed": 9,
    "vary": {"initial_pose": {"x": {"uniform": [-0.5, 0.5]}, "theta": {"uniform": [-1.0, 1.0]}},
             "plant": {"mass": {"within_percent": 10}, "half_track": {"within_percent": 5}},
             "disturbance": {"amplitude": {"values": [0.0, 8.0]}}},
}


def test_every_row_is_the_simulation_of_its_own_scenario_file():
    """The scenario a sample stands for, parsed as a user's file would be, gives that row's metrics exactly."""
    result = run_campaign(CampaignSpec.parse(MONTE_CARLO))
    table = result.arrays
    assert table.samples == 16 and result.evaluations == 48
    for sample in (0, 5, 11, 15):
        for slot in range(3):
            document = json.loads(json.dumps(result.scenario(sample, slot)))
            single = simulate(ScenarioSpec.parse(document).to_setup()).metrics
            assert table.sample_metrics(slot, sample) == single.as_dict(), (sample, slot)
    scenario = result.scenario(5, 2)
    assert scenario["controller"] == "bsc_npid" and scenario["robot"]["mass"] == 120.0  # the nominal model
    assert scenario["plant"]["mass"] == table.sample_parameters(5)["plant.mass"]


def test_progress_counts_simulations_and_the_chunks_change_nothing():
    spec = CampaignSpec.parse(MONTE_CARLO)
    seen: list[tuple[int, int]] = []
    chunked = run_campaign(spec, on_progress=lambda done, total, elapsed: seen.append((done, total)), chunk=9)
    whole = run_campaign(spec)
    assert [d for d, _ in seen] == [9, 18, 27, 36, 45, 48] and {t for _, t in seen} == {48}
    assert np.array_equal(chunked.arrays.metrics, whole.arrays.metrics)


def test_should_stop_cancels_between_chunks_and_keeps_the_samples_done():
    calls = []

    def stop() -> bool:
        calls.append(1)
        return len(calls) >= 2

    result = run_campaign(CampaignSpec.parse(MONTE_CARLO), should_stop=stop, chunk=6)
    assert result.stopped_by == "cancelled" and not result.complete
    assert result.arrays.samples == 4 and result.evaluations == 12  # two chunks of two samples × 3 controllers
    assert result.arrays.metrics.shape[1] == 4


def test_same_seed_same_samples_same_summary():
    spec = CampaignSpec.parse(MONTE_CARLO)
    first, second = run_campaign(spec), run_campaign(spec)
    assert np.array_equal(first.arrays.parameters, second.arrays.parameters)
    assert first.summary() == second.summary()
    assert {k: v for k, v in first.as_dict().items() if k != "elapsed"} == \
        {k: v for k, v in second.as_dict().items() if k != "elapsed"}
    other = run_campaign(spec.with_seed(10))
    assert not np.array_equal(first.arrays.parameters, other.arrays.parameters)
    assert other.summary() != first.summary()


def test_a_seedless_campaign_reports_the_seed_that_replays_it():
    spec = CampaignSpec.parse({**MONTE_CARLO, "seed": None})
    result = run_campaign(spec)
    replay = run_campaign(spec.with_seed(result.seed))
    assert np.array_equal(result.arrays.metrics, replay.arrays.metrics)


def test_diverging_samples_are_counted_and_ranked_worst():
    campaign = {"base": {"duration": 1.0}, "controllers": [{"controller": "bsc", "gains": {"k1": 500.0, "k2": 500.0}}],
                "vary": {"plant": {"mass": {"values": [12.0, 120.0]}}}}
    result = run_campaign(CampaignSpec.parse(campaign))
    summary = result.summary()["controllers"][0]
    diverged = [simulate(ScenarioSpec.parse(result.scenario(i, 0)).to_setup()).metrics.diverged for i in (0, 1)]
    assert diverged == [True, False]  # a tenth of the nominal mass makes these gains unstable
    assert summary["diverged"] == 0.5 and summary["diverged_count"] == 1
    assert summary["worst"][0]["sample"] == 0 and summary["worst"][0]["diverged"]
    assert summary["statistics"]["rms_epose"]["mean"] == result.arrays.sample_metrics(0, 1)["rms_epose"]


def test_torque_limits_frequencies_and_plant_offsets_reach_the_simulation():
    campaign = {"base": {"duration": 1.0, "disturbance": {"amplitude": 6.0}}, "samples": 3, "seed": 2,
                "controllers": [{"controller": "bsc_pid"}],
                "vary": {"plant": {"torque_limit": {"values": [20.45, 400.0]},
                                   "com_offset": {"normal": {"mean": 0.1, "std": 0.02}}},
                         "disturbance": {"frequency": {"uniform": [0.5, 5.0]}}}}
    result = run_campaign(CampaignSpec.parse(campaign))
    peak = [result.arrays.sample_metrics(0, i)["peak_torque"] for i in range(result.arrays.samples)]
    assert max(peak[:3]) <= 20.45 < max(peak[3:])  # Table 3.1's τ_max clips the commanded torque
    for sample in range(result.arrays.samples):
        scenario = result.scenario(sample, 0)
        assert scenario["plant"]["torque_limit"] in (20.45, 400.0)
        single = simulate(ScenarioSpec.parse(scenario).to_setup()).metrics
        assert result.arrays.sample_metrics(0, sample) == single.as_dict()


def test_a_torque_limited_sweep_counts_lost_tracking_beside_diverged():
    """Table 3.1's τ_max = 20.45 N·m leaves the thesis's gains far off the reference without diverging; the
    summary says so, and the rule agrees with each sample's own e_pose series over its last 10 %."""
    from wmrlab.campaigns.statistics import summarise
    from wmrlab.core.limits import LOST_TRACKING_EPOSE

    spec = CampaignSpec.parse({"name": "torque limits", "base": {"duration": 4.0, "trajectory": {"type": "linear"}},
                               "vary": {"plant": {"torque_limit": {"values": [20.45, 5000.0]}}}})
    result = run_campaign(spec)
    summary = summarise(result.arrays)
    for slot, entry in enumerate(summary["controllers"]):
        lost = []
        for sample in range(2):
            run = simulate(ScenarioSpec.parse(json.loads(json.dumps(result.scenario(sample, slot)))).to_setup())
            t = run.series[:, 0]
            e_pose = np.hypot(run.series[:, 11], run.series[:, 12])  # channels e_x, e_y
            tail = e_pose[t >= 0.9 * t[-1] - 1e-12].max()
            assert run.metrics.final_epose == pytest.approx(tail, rel=1e-12)  # kernel: sqrt; here: hypot
            lost.append(not run.metrics.diverged and tail > LOST_TRACKING_EPOSE)
        assert lost == [True, False], (entry["label"], lost)  # 20.45 N·m: lost; 5000 N·m: tracks
        assert entry["lost_tracking_count"] == 1 and entry["lost_tracking"] == 0.5
        assert entry["diverged_count"] == 0
    assert "lost tracking" in summary["lost_tracking_rule"]
