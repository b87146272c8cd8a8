"""The bounded Gaussian mutation: bounds, fixed genes, step size relative to each gene's range, shrinking."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from wmrlab.tuning.mutation import GaussianMutation

LOW = np.array([0.0, 0.0, 5.0, -1.0])
HIGH = np.array([100.0, 1.0, 5.0, 1.0])  # the third gene is fixed


def operator(seed=0, sigma=0.1, probability=None, shrink=0.0, generations=10):
    return GaussianMutation(LOW, HIGH, sigma, probability, shrink, generations, np.random.default_rng(seed))


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), sigma=st.floats(0.01, 1.0), probability=st.none() | st.floats(0.01, 1.0),
       generation=st.integers(0, 10))
def test_offspring_stay_within_bounds_and_fixed_genes_never_move(seed, sigma, probability, generation):
    rng = np.random.default_rng(seed)
    offspring = rng.uniform(LOW, HIGH, size=(16, 4))
    out = operator(seed, sigma, probability).mutate(offspring, generation)
    assert out.shape == offspring.shape
    assert np.all(out >= LOW) and np.all(out <= HIGH)
    assert np.all(out[:, 2] == 5.0)


def test_step_size_is_a_fraction_of_each_genes_range():
    # Genes at the centre of their range, sigma small enough that clipping is negligible (5 σ inside).
    centre = (LOW + HIGH) / 2
    offspring = np.tile(centre, (40_000, 1))
    out = operator(sigma=0.1, probability=1.0).mutate(offspring, 0)
    steps = out - centre
    expected = 0.1 * (HIGH - LOW)
    np.testing.assert_allclose(steps[:, [0, 1, 3]].std(axis=0), expected[[0, 1, 3]], rtol=0.02)
    np.testing.assert_allclose(steps[:, [0, 1, 3]].mean(axis=0), 0.0, atol=0.02 * expected[[0, 1, 3]].max())


def test_shrink_narrows_the_step_linearly_to_the_last_generation():
    m = operator(sigma=0.2, shrink=0.75, generations=10)
    np.testing.assert_allclose(m.scale(0), 0.2 * (HIGH - LOW))
    np.testing.assert_allclose(m.scale(10), 0.2 * 0.25 * (HIGH - LOW))
    np.testing.assert_allclose(m.scale(4), 0.2 * (1 - 0.75 * 0.4) * (HIGH - LOW))


def test_default_probability_mutates_at_least_one_free_gene():
    offspring = np.tile((LOW + HIGH) / 2, (2_000, 1))
    changed = operator(probability=None).mutate(offspring, 0) != offspring
    assert changed.any(axis=1).all()
    # 1/n per free gene plus one forced: on average between 1 and 2 genes of the three free ones
    assert 1.0 < changed.sum(axis=1).mean() < 2.0
    assert not changed[:, 2].any()


def test_explicit_probability_is_the_per_gene_rate():
    offspring = np.tile((LOW + HIGH) / 2, (20_000, 1))
    changed = operator(probability=0.3).mutate(offspring, 0) != offspring
    np.testing.assert_allclose(changed[:, [0, 1, 3]].mean(), 0.3, atol=0.01)


def test_same_generator_seed_gives_the_same_offspring():
    offspring = np.random.default_rng(1).uniform(LOW, HIGH, size=(8, 4))
    a = operator(seed=5).mutate(offspring, 3)
    b = operator(seed=5).mutate(offspring, 3)
    c = operator(seed=6).mutate(offspring, 3)
    assert np.array_equal(a, b) and not np.array_equal(a, c)
    assert np.array_equal(offspring, np.random.default_rng(1).uniform(LOW, HIGH, size=(8, 4)))  # input untouched
