"""Benchmark statistics against hand-computed values and data whose answer is known."""

from __future__ import annotations

import numpy as np
import pytest

from wmrlab.benchmark.result import CellResult, best_so_far_at
from wmrlab.benchmark.statistics import anytime_curves, cell_summaries, compare, controller_tests, holm


def cell(controller="bsc", scenario="s", optimizer="ga", seed=1, best=1.0, anytime=None):
    return CellResult(controller=controller, scenario=scenario, optimizer=optimizer, seed=seed,
                      best_objective=best, best_gains={"kx": float(seed)}, evaluations=100, elapsed=0.1,
                      stopped_by="budget", diverged_best=False, anytime=anytime or [[100, best]])


def test_holm_by_hand():
    # sorted 0.005·4 = 0.02, 0.01·3 = 0.03, 0.03·2 = 0.06, 0.04·1 = 0.04 → kept monotone at 0.06
    assert holm([0.01, 0.04, 0.03, 0.005]) == pytest.approx([0.03, 0.06, 0.06, 0.02])
    assert holm([0.5, 0.9]) == pytest.approx([1.0, 1.0])


def test_a_clearly_worse_group_loses_significantly_and_equal_groups_tie():
    rng = np.random.default_rng(1)
    base = rng.random(15)
    samples = {"a": base, "b": base + 1.0, "c": base.copy()}
    result = compare(samples, alpha=0.05)
    pairs = {(p["a"], p["b"]): p for p in result["pairs"]}
    assert pairs[("a", "b")]["better"] == "a" and pairs[("a", "b")]["significant"]
    assert pairs[("b", "c")]["better"] == "c" and pairs[("b", "c")]["significant"]
    assert pairs[("a", "c")]["p"] == 1.0 and pairs[("a", "c")]["better"] is None
    assert not pairs[("a", "c")]["significant"]
    assert result["friedman"]["p"] < 0.05 and result["friedman"]["blocks"] == 15
    assert result["mean_ranks"]["b"] == 3.0


def test_noise_alone_is_not_significant():
    rng = np.random.default_rng(2)
    samples = {name: rng.random(12) for name in ("a", "b", "c")}
    result = compare(samples, alpha=0.05)
    assert not any(p["significant"] for p in result["pairs"])
    assert all(p["p_holm"] >= p["p"] for p in result["pairs"])


def test_cell_summaries_are_median_iqr_best_and_worst_over_seeds():
    values = [0.4, 0.1, 0.3, 0.9, 0.2]
    summary, = cell_summaries([cell(seed=i, best=v) for i, v in enumerate(values)])
    q25, q75 = np.percentile(values, [25, 75])
    assert summary["median"] == 0.3 and summary["worst"] == 0.9 and summary["best"] == 0.1
    assert summary["iqr"] == pytest.approx(q75 - q25) and summary["best_seed"] == 1 and summary["n"] == 5


def test_best_so_far_is_a_step_function_of_simulations():
    anytime = [[10, 5.0], [20, 3.0], [30, 3.0], [40, 1.0]]
    assert best_so_far_at(anytime, np.array([5, 10, 19, 20, 39, 40, 1000])).tolist() == \
        [np.inf, 5.0, 5.0, 3.0, 3.0, 1.0, 1.0]


def test_anytime_curves_take_the_median_over_seeds():
    cells = [cell(seed=1, anytime=[[10, 4.0], [20, 2.0]]), cell(seed=2, anytime=[[10, 6.0], [20, 1.0]]),
             cell(seed=3, anytime=[[10, 5.0], [20, 5.0]])]
    curve, = anytime_curves(cells, budget=20, first=10, points=2)
    assert curve["simulations"] == [10, 20] and curve["median"] == [5.0, 2.0]


def test_controller_tests_pair_controllers_by_optimizer_and_seed():
    cells = [cell("bsc_pid", "s", o, seed, best=1.0 + 0.01 * seed) for o in ("ga", "de") for seed in range(8)]
    cells += [cell("bsc_npid", "s", o, seed, best=2.0 + 0.01 * seed) for o in ("ga", "de") for seed in range(8)]
    tests, = controller_tests(cells, alpha=0.05)
    pair, = tests["pairs"]
    assert tests["blocks"] == 16 and pair["better"] == "bsc_pid" and pair["significant"]
