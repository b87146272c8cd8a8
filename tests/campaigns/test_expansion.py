"""Expanding a campaign into samples: grid order, common random draws, distributions, determinism."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from scipy import stats

from wmrlab.campaigns import CampaignSpec
from wmrlab.campaigns.expansion import expand

BASE = {"duration": 1.0, "robot": {"mass": 120.0}, "plant": {"mass": 100.0}}


def _spec(vary: dict, **extra) -> CampaignSpec:
    return CampaignSpec.parse({"base": BASE, "vary": vary, **extra})


def test_the_grid_is_the_cartesian_product_with_the_last_quantity_fastest():
    spec = _spec({"disturbance": {"amplitude": {"values": [0.0, 4.0]}, "frequency": {"linspace": [1, 3, 3]}},
                  "initial_pose": {"x": {"values": [-1.0, 1.0]}}})
    samples = expand(spec, seed=0)
    expected = list(itertools.product([0.0, 4.0], [1.0, 2.0, 3.0], [-1.0, 1.0]))
    assert samples.names == ("disturbance.amplitude", "disturbance.frequency", "initial_pose.x")
    assert [tuple(row) for row in samples.values] == expected
    assert samples.grid_shape == (2, 3, 2)
    assert [tuple(i) for i in samples.grid_index] == list(itertools.product(range(2), range(3), range(2)))


def test_percentages_are_of_the_base_plant_not_the_nominal_model():
    samples = expand(_spec({"plant": {"mass": {"percent": [-10.0, 0.0, 25.0]}}}), seed=0)
    assert samples.values[:, 0] == pytest.approx([90.0, 100.0, 125.0])


def test_the_same_draws_at_every_grid_point():
    spec = _spec({"disturbance": {"amplitude": {"values": [0.0, 6.0, 12.0]}},
                  "initial_pose": {"theta": {"uniform": [-1.0, 1.0]}}}, samples=50, seed=3)
    samples = expand(spec, seed=3)
    theta = samples.values[:, 1].reshape(3, 50)
    assert (theta == theta[0]).all()
    assert samples.draw.tolist() == list(range(50)) * 3


def test_same_seed_same_samples_other_seed_other_samples():
    vary = {"plant": {"mass": {"within_percent": 10}, "inertia": {"normal": {"mean": 15.0, "std": 1.0}}},
            "initial_pose": {"x": {"uniform": [0.0, 3.0]}}}
    spec = _spec(vary, samples=200, seed=11)
    first, again, other = expand(spec, 11), expand(spec, 11), expand(spec, 12)
    assert np.array_equal(first.values, again.values)
    assert not np.array_equal(first.values, other.values)


def test_uniform_and_percentage_draws_stay_in_their_boxes():
    vary = {"plant": {"mass": {"within_percent": 10}}, "initial_pose": {"y": {"uniform": [-2.0, 0.5]}}}
    samples = expand(_spec(vary, samples=5000, seed=1), 1)
    assert samples.names == ("initial_pose.y", "plant.mass")  # the fixed order, not the document's
    y, mass = samples.values.T
    assert mass.min() >= 90.0 and mass.max() <= 110.0  # of the plant's 100 kg
    assert y.min() >= -2.0 and y.max() <= 0.5
    # Kolmogorov–Smirnov against the uniform law
    assert stats.kstest(y, stats.uniform(loc=-2.0, scale=2.5).cdf).pvalue > 1e-3


def test_a_truncated_normal_follows_scipys_law_inside_its_bounds():
    normal = {"mean": 0.0, "std": 0.5, "low": -0.4, "high": 1.0}
    values = expand(_spec({"initial_pose": {"theta": {"normal": normal}}}, samples=20000, seed=5), 5).values[:, 0]
    assert values.min() >= -0.4 and values.max() <= 1.0
    law = stats.truncnorm(-0.4 / 0.5, 1.0 / 0.5, loc=0.0, scale=0.5)
    assert values.mean() == pytest.approx(law.mean(), abs=4 * law.std() / np.sqrt(values.size))
    assert stats.kstest(values, law.cdf).pvalue > 1e-3


def test_an_unbounded_normal_is_cut_at_three_standard_deviations():
    values = expand(_spec({"disturbance": {"frequency": {"normal": {"mean": 2.0, "std": 0.2}}}},
                          samples=5000, seed=2), 2).values[:, 0]
    assert values.min() >= 1.4 and values.max() <= 2.6
