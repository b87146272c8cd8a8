"""The population objective against single simulations, and the divergence penalty."""

from __future__ import annotations

import numpy as np
import pytest

from wmrlab.core import simulate
from wmrlab.core.gains import BSCGains, gain_names, gains_dict, thesis_gains
from wmrlab.scenario import ScenarioSpec
from wmrlab.tuning.objective import DIVERGED, PopulationObjective

THESIS_BSC = [9.7540, 79.0517, 24.5095, 35.1660, 87.0829]
# k2 far beyond what RK4 at dt = 1 ms can integrate: the run blows up within milliseconds; the larger k2,
# the sooner.
DIVERGING = [[9.7540, 79.0517, 24.5095, 35.1660, 5_000.0], [9.7540, 79.0517, 24.5095, 35.1660, 1e5],
             [1e5] * 5]


def scenario(**fields) -> ScenarioSpec:
    return ScenarioSpec.parse({"controller": "bsc", "duration": 1.0, **fields})


@pytest.mark.parametrize("metric", ["itae", "iae", "ise", "rms_epose"])
def test_each_row_equals_a_single_simulation(metric):
    spec = scenario()
    rows = np.array([THESIS_BSC, [20.0, 50.0, 10.0, 60.0, 40.0]])
    score = PopulationObjective("bsc", [(spec, 1.0)], metric)(rows)
    for row, value in zip(rows, score.objective):
        single = simulate(spec.with_controller("bsc", dict(zip(gain_names("bsc"), row))).to_setup())
        assert value == pytest.approx(getattr(single.metrics, metric), rel=1e-12)
    assert not score.diverged.any()


def test_several_scenarios_sum_with_their_weights():
    a, b = scenario(), scenario(initial_pose=[0.5, -0.5, 1.0], trajectory={"type": "circle"})
    rows = np.array([THESIS_BSC])
    combined = PopulationObjective("bsc", [(a, 2.0), (b, 0.5)], "itae")(rows).objective[0]
    alone = [PopulationObjective("bsc", [(s, 1.0)], "itae")(rows).objective[0] for s in (a, b)]
    assert combined == pytest.approx(2.0 * alone[0] + 0.5 * alone[1], rel=1e-12)


def test_diverged_runs_get_a_finite_penalty_worse_than_any_converged_run():
    spec = scenario()
    rows = np.array([THESIS_BSC, [0.0] * 5, *DIVERGING])
    score = PopulationObjective("bsc", [(spec, 1.0)], "itae")(rows)
    assert score.diverged.tolist() == [False, False, True, True, True]
    assert np.isfinite(score.objective).all()
    converged, diverged = score.objective[:2], score.objective[2:]
    assert diverged.min() > converged.max()
    assert (diverged > DIVERGED).all() and (diverged <= 2 * DIVERGED).all()
    # The raw partial ITAE of a run that blew up at once is tiny: without the penalty it would win.
    raw = simulate(spec.with_controller("bsc", gains_dict(BSCGains(*DIVERGING[2]))).to_setup()).metrics
    assert raw.diverged and raw.itae < converged.min()


def test_the_penalty_orders_diverged_runs_by_how_long_they_lasted():
    spec = scenario()
    rows = np.array(DIVERGING)
    score = PopulationObjective("bsc", [(spec, 1.0)], "itae")(rows)
    lasted = [simulate(spec.with_controller("bsc", gains_dict(BSCGains(*r))).to_setup()).metrics.diverged_at
              for r in DIVERGING]
    assert lasted[0] > lasted[1] > lasted[2]
    assert score.objective[0] < score.objective[1] < score.objective[2]
    # DIVERGED · (2 − f), f the fraction of the horizon survived
    np.testing.assert_allclose(score.objective, DIVERGED * (2 - np.array(lasted) / spec.duration), rtol=1e-12)


def test_of_evaluates_one_gain_set():
    spec = scenario()
    objective = PopulationObjective("bsc", [(spec, 1.0)], "itae")
    assert objective.of(gains_dict(thesis_gains("bsc"))) == pytest.approx(
        simulate(spec.to_setup()).metrics.itae, rel=1e-12)
