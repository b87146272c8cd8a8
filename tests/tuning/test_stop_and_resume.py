"""A tuning polls `should_stop` between chunks of a batch, not only between generations, and a stopped run's
checkpoint resumes it to the same gains and history as a run never stopped (replayed batches not simulated)."""

from __future__ import annotations

import numpy as np
import pytest

import wmrlab.tuning.runner as runner
from wmrlab.tuning import TuningSpec, run_tuning
from wmrlab.tuning.objective import PopulationObjective

SPECS = {
    "ga": {"controller": "bsc", "population": 12, "generations": 6, "seed": 11, "scenario": {"duration": 1.0}},
    "de": {"controller": "bsc", "optimizer": {"type": "de"}, "population": 8, "budget": 64, "seed": 3,
           "scenario": {"duration": 1.0}},
}


class CountingObjective:
    """The spec's objective, counting the rows it simulates."""

    def __init__(self, spec):
        self.objective = PopulationObjective.for_spec(spec)
        self.rows = 0

    def __call__(self, genes):
        self.rows += len(genes)
        return self.objective(genes)


def stop_after(polls: int):
    calls = [0]

    def should_stop() -> bool:
        calls[0] += 1
        return calls[0] > polls
    return should_stop, calls


def test_a_batch_is_simulated_in_chunks_with_should_stop_polled_between_them(monkeypatch):
    spec = TuningSpec.parse(SPECS["ga"])
    steps = round(1.0 / spec.scenarios[0][0].dt) + 1
    monkeypatch.setattr(runner, "STEPS_PER_CHECK", 3 * steps)  # three rows a chunk: four chunks a batch
    objective = CountingObjective(spec)
    should_stop, calls = stop_after(2)
    result = run_tuning(spec, should_stop=should_stop, objective=objective)
    # three chunks of the first batch, each but the first after a poll; the third poll stops: the last chunk
    # is not simulated
    assert objective.rows == 9 and calls[0] == 3
    assert result.stopped_by == "cancelled" and result.history == [] and result.best_gains == {}


@pytest.mark.parametrize("optimizer", sorted(SPECS))
def test_a_stopped_tuning_resumed_from_its_checkpoint_ends_as_one_never_stopped(optimizer):
    spec = TuningSpec.parse(SPECS[optimizer])
    whole = run_tuning(spec)
    should_stop, _ = stop_after(3)
    stopped = run_tuning(spec, should_stop=should_stop)
    assert stopped.stopped_by == "cancelled" and 0 < len(stopped.history) < len(whole.history)
    objective = CountingObjective(spec)
    resumed = run_tuning(spec, objective=objective, resume=stopped.checkpoint)
    assert resumed.best_gains == whole.best_gains and resumed.best_objective == whole.best_objective
    assert [r.best for r in resumed.history] == [r.best for r in whole.history]
    assert resumed.evaluations == whole.evaluations
    assert objective.rows == whole.evaluations - stopped.evaluations  # the replayed batches cost nothing


def test_a_checkpoint_of_another_spec_is_not_replayed():
    spec = TuningSpec.parse(SPECS["ga"])
    other = TuningSpec.parse({**SPECS["ga"], "seed": 12})
    should_stop, _ = stop_after(3)
    stopped = run_tuning(other, should_stop=should_stop)
    checkpoint = {**stopped.checkpoint, "seed": 11}
    resumed = run_tuning(spec, resume=checkpoint)
    whole = run_tuning(spec)
    assert resumed.best_gains == whole.best_gains
    assert np.isfinite(resumed.best_objective)
