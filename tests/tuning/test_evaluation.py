"""A population evaluated in chunks scores bit for bit as evaluated whole; a tuning keeps its gains and history."""

from __future__ import annotations

import numpy as np
import pytest

from wmrlab.tuning import TuningSpec, run_tuning
from wmrlab.tuning.evaluation import BatchFanOut, evaluate_here
from wmrlab.tuning.objective import PopulationObjective

SPEC = {"controller": "bsc_npid", "population": 12, "generations": 3, "seed": 11, "elitism": 1,
        "scenarios": [{"scenario": {"duration": 0.8, "initial_pose": [0.4, -0.3, 0.2]}, "weight": 1.0},
                      {"scenario": {"duration": 0.6, "trajectory": {"type": "circle"}}, "weight": 0.5}]}


def spec_objective(spec: TuningSpec) -> PopulationObjective:
    return PopulationObjective(spec.controller, spec.scenarios, spec.objective)


def test_chunks_score_exactly_as_the_whole_batch():
    spec = TuningSpec.parse(SPEC)
    objective = spec_objective(spec)
    low, high = np.array([spec.full_bounds()[n] for n in spec.gene_names]).T
    genes = np.random.default_rng(3).uniform(low, high, size=(23, len(low)))
    whole = objective(genes)
    chunked = BatchFanOut(evaluate_here, min_rows=2, chunk_rows=5).wrap(objective)
    parts = chunked(genes)
    assert chunked.batches_fanned_out == 1
    assert np.array_equal(parts.objective, whole.objective) and np.array_equal(parts.diverged, whole.diverged)


def test_a_batch_below_the_threshold_is_evaluated_in_one_call():
    spec = TuningSpec.parse(SPEC)
    calls: list[int] = []

    def count(objective, chunks):
        calls.append(len(chunks))
        return evaluate_here(objective, chunks)

    chunked = BatchFanOut(count, min_rows=50, chunk_rows=4).wrap(spec_objective(spec))
    chunked(np.ones((12, len(spec.gene_names))))
    assert calls == [] and chunked.batches_fanned_out == 0


def test_a_tuning_with_fanned_out_batches_has_the_same_gains_and_history():
    spec = TuningSpec.parse(SPEC)
    plain = run_tuning(spec)
    chunked = BatchFanOut(evaluate_here, min_rows=4, chunk_rows=3).wrap(spec_objective(spec))
    fanned = run_tuning(spec, objective=chunked)
    assert chunked.batches_fanned_out == len(plain.history)  # the initial population and every generation
    assert fanned.best_gains == plain.best_gains and fanned.best_objective == plain.best_objective
    assert [(r.best, r.mean, r.worst, r.best_gains) for r in fanned.history] == \
        [(r.best, r.mean, r.worst, r.best_gains) for r in plain.history]


def test_mismatched_chunk_scores_are_an_error():
    spec = TuningSpec.parse(SPEC)
    chunked = BatchFanOut(lambda objective, chunks: [objective(chunks[0])], 2, 3).wrap(spec_objective(spec))
    with pytest.raises(RuntimeError, match="do not match"):
        chunked(np.ones((7, len(spec.gene_names))))
