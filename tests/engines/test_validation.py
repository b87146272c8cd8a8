"""`[validate]` of a tuning: its best distinct gain sets re-simulated in MuJoCo and in wmrlab's model, each
set's objective in both, their ratio, and the two rankings' Spearman correlation."""

from __future__ import annotations

import pytest

from wmrlab.core.simulate import simulate
from wmrlab.scenario import ScenarioSpec, SpecValidationError
from wmrlab.tuning import TuningSpec
from wmrlab.tuning.validation import candidates, in_engine, validate_gains

SCENARIO = {"robot": "turtlebot3_burger", "duration": 3.0, "control": {"rate": 30.0},
            "trajectory": {"type": "circle", "radius": 0.5, "omega": 0.2}}
SPEC = {"controller": "bsc", "population": 4, "generations": 2, "objective": "rms_epose", "scenario": SCENARIO}


def test_the_candidates_are_the_best_distinct_gain_sets_of_the_history_and_the_front():
    a, b, c = {"kx": 1.0}, {"kx": 2.0}, {"kx": 3.0}
    history = [{"best_gains": c, "best": 0.3}, {"best_gains": b, "best": 0.2}, {"best_gains": b, "best": 0.2},
               {"best_gains": a, "best": 0.1}]
    front = [{"gains": {"kx": 4.0}, "rms_epose": 0.15}, {"gains": a, "rms_epose": 0.1}]
    assert candidates(history, front, "rms_epose", 3) == [(a, 0.1), ({"kx": 4.0}, 0.15), (b, 0.2)]
    assert len(candidates(history, None, "rms_epose", 10)) == 3


def test_validate_is_a_spec_field_outside_the_content_hash_and_refused_when_bad():
    plain, checked = TuningSpec.parse(SPEC), TuningSpec.parse({**SPEC, "validate": {"top": 5}})
    assert plain.validate_in is None and checked.validate_in.top == 5 and checked.validate_in.engine == "mujoco"
    assert plain.content_hash() == checked.content_hash() and "validate" not in plain.normalised()
    assert TuningSpec.parse(checked.normalised()).validate_in == checked.validate_in
    with pytest.raises(SpecValidationError, match="validate.engine"):
        TuningSpec.parse({**SPEC, "validate": {"engine": "bullet"}})
    with pytest.raises(SpecValidationError, match="validate.top"):
        TuningSpec.parse({**SPEC, "validate": {"top": 1}})


def test_each_set_is_scored_in_both_engines_as_its_own_runs_score_it_and_the_ranks_agree():
    spec = TuningSpec.parse(SPEC)
    base = {"kx": 9.754, "ky": 79.0517, "kth": 24.5095, "k1": 5.0, "k2": 5.0}
    sets = [base, {**base, "ky": 20.0, "kth": 5.0}, {**base, "kx": 0.5, "ky": 2.0, "kth": 1.0}]
    out = validate_gains(spec, sets)
    assert out["engine"] == "mujoco" and out["objective"] == "rms_epose" and len(out["sets"]) == 3
    for gains, entry in zip(sets, out["sets"]):
        scenario = ScenarioSpec.parse({**SCENARIO, "controller": "bsc", "gains": gains})
        assert entry["wmrlab"] == pytest.approx(simulate(scenario.to_setup()).metrics.rms_epose, rel=1e-12)
        in_mujoco = in_engine(scenario, "mujoco").to_setup()
        assert in_mujoco.engine is not None
        assert entry["mujoco"] == pytest.approx(simulate(in_mujoco).metrics.rms_epose, rel=1e-12)
        assert entry["ratio"] == pytest.approx(entry["mujoco"] / entry["wmrlab"])
    # gains from good to poor: both engines rank them alike
    assert [e["wmrlab"] for e in out["sets"]] == sorted(e["wmrlab"] for e in out["sets"])
    assert out["spearman"] == pytest.approx(1.0)


def test_the_leaders_keep_the_best_distinct_converged_gain_sets_scored():
    import numpy as np

    from wmrlab.tuning.leaders import Leaders
    from wmrlab.tuning.objective import PopulationScore

    def objective(genes):  # J = the first gene; a row whose second gene is 9 diverges
        return PopulationScore(objective=genes[:, 0].copy(), diverged=genes[:, 1] == 9.0)

    leaders = Leaders(objective, "bsc", "itae", top=2)
    rows = np.array([[3.0, 0, 0, 0, 0], [1.0, 9.0, 0, 0, 0], [2.0, 0, 0, 0, 0], [3.0, 0, 0, 0, 0]])
    assert np.array_equal(leaders(rows).objective, rows[:, 0])
    leaders(np.array([[2.5, 0, 0, 0, 0]]))
    assert leaders.entries() == [{"gains": {"kx": 2.0, "ky": 0.0, "kth": 0.0, "k1": 0.0, "k2": 0.0}, "itae": 2.0},
                                 {"gains": {"kx": 2.5, "ky": 0.0, "kth": 0.0, "k1": 0.0, "k2": 0.0}, "itae": 2.5}]
