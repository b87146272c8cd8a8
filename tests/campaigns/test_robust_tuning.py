"""Robust tuning: the campaign objective against one-by-one simulations, the GA through wmrlab.tuning."""

from __future__ import annotations

import numpy as np
import pytest

from wmrlab.campaigns import CampaignSpec, run_campaign
from wmrlab.campaigns.expansion import expand
from wmrlab.campaigns.robust import CampaignObjective, run_robust_tuning, tuning_subset, with_tuned
from wmrlab.core import simulate
from wmrlab.core.gains import gain_names, gains_dict, thesis_gains
from wmrlab.scenario import ScenarioSpec
from wmrlab.tuning.objective import DIVERGED

CAMPAIGN = {
    "base": {"duration": 1.0}, "samples": 20, "seed": 4, "controllers": [{"controller": "bsc"}],
    "vary": {"initial_pose": {"x": {"uniform": [-0.5, 0.5]}}, "plant": {"mass": {"within_percent": 10}}},
    "tuning": {"controller": "bsc", "statistic": "worst", "samples": 5, "population": 6, "generations": 3,
               "seed": 1},
}


def _itae_one_by_one(spec: CampaignSpec, samples, subset, gains: dict) -> list[float]:
    base = spec.controllers[0].scenario.normalised()
    out = []
    for i in subset:
        data = {**base, "gains": gains, "initial_pose": [samples.parameters(i)["initial_pose.x"], 0.0, 0.0],
                "plant": {**base["robot"], "mass": samples.parameters(i)["plant.mass"]}}
        out.append(simulate(ScenarioSpec.parse(data).to_setup()).metrics.itae)
    return out


@pytest.mark.parametrize("statistic, combine", [("mean", np.mean), ("worst", np.max)])
def test_the_objective_is_the_mean_or_worst_of_the_samples_simulated_one_by_one(statistic, combine):
    spec = CampaignSpec.parse(CAMPAIGN)
    samples = expand(spec, 4)
    subset = tuning_subset(len(samples), 5, 4)
    objective = CampaignObjective(spec.controllers[0], samples, subset, "itae", statistic)
    thesis = gains_dict(thesis_gains("bsc"))
    other = {**thesis, "kx": 3.0, "k2": 40.0}
    score = objective(np.array([[g[n] for n in gain_names("bsc")] for g in (thesis, other)]))
    for row, gains in enumerate((thesis, other)):
        assert score.objective[row] == pytest.approx(combine(_itae_one_by_one(spec, samples, subset, gains)),
                                                     rel=1e-12)
    assert not score.diverged.any()


def test_gains_that_diverge_on_one_sample_get_the_divergence_penalty():
    spec = CampaignSpec.parse(CAMPAIGN)
    samples = expand(spec, 4)
    objective = CampaignObjective(spec.controllers[0], samples, np.arange(3), "itae", "mean")
    unstable = {**gains_dict(thesis_gains("bsc")), "k1": 5e4, "k2": 5e4}
    score = objective(np.array([[unstable[n] for n in gain_names("bsc")]]))
    assert score.diverged[0] and DIVERGED <= score.objective[0] <= 2 * DIVERGED


def test_the_subset_is_fixed_by_the_seed_and_spans_at_most_every_sample():
    assert np.array_equal(tuning_subset(100, 7, 3), tuning_subset(100, 7, 3))
    assert len(set(tuning_subset(100, 7, 3))) == 7
    assert tuning_subset(5, 9, 3).tolist() == [0, 1, 2, 3, 4]


def test_robust_tuning_is_reproducible_and_its_gains_join_the_campaign():
    spec = CampaignSpec.parse(CAMPAIGN)
    first, second = run_robust_tuning(spec), run_robust_tuning(spec)
    assert first.result.best_gains == second.result.best_gains and first.subset == second.subset
    samples = expand(spec, first.seed)
    objective = CampaignObjective(spec.controllers[0], samples, np.array(first.subset), "itae", "worst")
    assert objective.of(first.result.best_gains) == pytest.approx(first.result.best_objective, rel=1e-12)
    assert len(first.result.history) == 4  # generations 0 … 3
    tuned = with_tuned(spec, first)
    assert [c.label for c in tuned.controllers] == ["BSC", "BSC (robust worst)"]
    assert tuned.controllers[1].gains == first.result.best_gains
    result = run_campaign(tuned)
    assert result.arrays.metrics.shape == (2, 20, result.arrays.metrics.shape[2])
