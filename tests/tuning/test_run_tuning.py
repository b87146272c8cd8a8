"""run_tuning: determinism, bounds, history consistency, stop criteria, cancellation, a known optimum."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import minimize_scalar

from wmrlab.core import simulate
from wmrlab.core.gains import gains_dict, thesis_gains
from wmrlab.tuning import GenerationReport, TuningResult, TuningSpec, run_tuning
from wmrlab.tuning.objective import PopulationObjective
from wmrlab.tuning.runner import objective_of


def small_spec(**overrides) -> TuningSpec:
    """BSC+NPID on 1 s of the linear reference, population 10, 6 generations, seed 7."""
    data = {"controller": "bsc_npid", "population": 10, "generations": 6, "seed": 7,
            "scenario": {"duration": 1.0, "name": "linear, 1 s"}}
    return TuningSpec.parse({**data, **overrides})


def history_values(result: TuningResult) -> list[tuple]:
    return [(r.generation, r.best, r.mean, r.worst, tuple(r.best_gains.values()), r.evaluations, r.diverged)
            for r in result.history]


@pytest.mark.parametrize("mutation", [{}, {"type": "pygad_random", "probability": 0.3}])
def test_same_spec_and_seed_give_identical_gains_and_history(mutation):
    a = run_tuning(small_spec(mutation=mutation))
    b = run_tuning(small_spec(mutation=mutation))
    assert a.best_gains == b.best_gains and a.best_objective == b.best_objective
    assert history_values(a) == history_values(b)
    c = run_tuning(small_spec(mutation=mutation, seed=8))
    assert history_values(c) != history_values(a)


def test_every_evaluated_individual_lies_within_its_bounds(monkeypatch):
    seen = []
    original = PopulationObjective.__call__

    def recording(self, genes):
        seen.append(np.array(genes, dtype=float))
        return original(self, genes)

    monkeypatch.setattr(PopulationObjective, "__call__", recording)
    bounds = {"kx": [10, 20], "ki1": [0.2, 0.3], "kp2": [50, 50]}
    spec = small_spec(bounds=bounds, mutation={"sigma": 0.5})  # wide steps: many proposals hit the bounds
    result = run_tuning(spec)
    genes = np.vstack(seen)
    full = spec.full_bounds()
    low = np.array([full[n][0] for n in spec.gene_names])
    high = np.array([full[n][1] for n in spec.gene_names])
    assert genes.shape[0] == result.evaluations
    assert np.all(genes >= low) and np.all(genes <= high)
    assert np.all(genes[:, spec.gene_names.index("kp2")] == 50.0)
    assert (genes == high).any() or (genes == low).any()  # clipping happened and stayed inside


def test_history_is_consistent_with_elitism():
    spec = small_spec(population=12, generations=8, elitism=2)
    seen: list[GenerationReport] = []
    result = run_tuning(spec, on_generation=seen.append)
    assert seen == result.history
    assert [r.generation for r in result.history] == list(range(9))
    bests = [r.best for r in result.history]
    assert all(later <= earlier for earlier, later in zip(bests, bests[1:]))  # elites survive
    assert all(r.best <= r.mean <= r.worst for r in result.history)
    assert result.best_objective == bests[-1] == min(bests)
    # the initial population is simulated in full; later, everything but the elites at most
    evaluations = [r.evaluations for r in result.history]
    assert evaluations[0] == 12
    assert all(0 < b - a <= 12 - 2 for a, b in zip(evaluations, evaluations[1:]))
    assert result.evaluations == evaluations[-1]
    assert all(b >= a for a, b in zip([r.elapsed for r in result.history], [r.elapsed for r in result.history][1:]))
    assert result.history[0].eta is None and result.history[-1].eta == pytest.approx(0.0, abs=1e-9)
    assert result.stopped_by == "generations"


def test_reported_objective_is_that_of_the_reported_gains():
    result = run_tuning(small_spec())
    assert objective_of(result.spec, result.best_gains) == result.best_objective
    assert result.history[-1].best_gains == result.best_gains
    (entry,) = result.metrics
    tuned = result.spec.scenarios[0][0].with_controller("bsc_npid", result.best_gains)
    assert entry["content_hash"] == tuned.content_hash()
    assert entry["metrics"] == simulate(tuned.to_setup()).metrics.as_dict()
    assert entry["objective"] == pytest.approx(result.best_objective, rel=1e-12)
    assert (entry["name"], entry["weight"]) == ("linear, 1 s", 1.0)


def test_cancellation_is_polled_between_generations():
    polls = []

    def should_stop():
        polls.append(1)
        return len(polls) >= 3

    result = run_tuning(small_spec(generations=20), should_stop=should_stop)
    assert result.stopped_by == "cancelled"
    assert [r.generation for r in result.history] == [0, 1, 2]
    assert len(polls) == 3


def test_cancelled_before_the_first_generation_keeps_the_initial_population():
    result = run_tuning(small_spec(), should_stop=lambda: True)
    assert result.stopped_by == "cancelled" and len(result.history) == 1
    assert result.evaluations == 10 and result.best_objective == result.history[0].best


def test_target_stops_once_reached():
    free = run_tuning(small_spec(generations=10))
    bests = [r.best for r in free.history]
    target = bests[4]  # reached at some generation ≤ 4 with this seed
    first = next(i for i, b in enumerate(bests) if b <= target)
    result = run_tuning(small_spec(generations=10, stop={"target": target}))
    assert result.stopped_by == "target"
    assert len(result.history) == first + 1 and result.best_objective <= target


def test_stall_stops_after_n_generations_without_improvement():
    # Every gain fixed: the objective cannot change, so it stalls from generation 1 on.
    fixed = {name: [value, value] for name, value in gains_dict(thesis_gains("bsc_npid")).items()}
    result = run_tuning(small_spec(generations=30, bounds=fixed, stop={"stall_generations": 4}))
    assert result.stopped_by == "stall"
    assert [r.generation for r in result.history] == [0, 1, 2, 3, 4]
    assert len({r.best for r in result.history}) == 1


def test_time_budget_stops_the_run():
    result = run_tuning(small_spec(generations=1000, stop={"time_budget": 1e-6}))
    assert result.stopped_by == "time" and len(result.history) == 1


def test_stop_generations_limits_the_run():
    spec = TuningSpec.parse({"controller": "bsc", "population": 6, "seed": 1, "scenario": {"duration": 0.5},
                             "stop": {"generations": 3}})
    result = run_tuning(spec)
    assert [r.generation for r in result.history] == [0, 1, 2, 3] and result.stopped_by == "generations"


def test_a_one_gene_optimum_matches_scipy():
    """BSC's Kθ alone (the other gains fixed at Table 5.9's): the GA finds the minimiser scipy finds."""
    thesis = gains_dict(thesis_gains("bsc"))
    bounds = {name: [value, value] for name, value in thesis.items()}
    bounds["kth"] = [0, 100]
    spec = small_spec(controller="bsc", population=16, generations=25, bounds=bounds,
                      scenario={"duration": 2.0})

    def objective(kth: float) -> float:
        return objective_of(spec, {**thesis, "kth": kth})

    grid = np.linspace(0, 100, 101)
    values = [objective(k) for k in grid]
    i = int(np.argmin(values))
    assert 0 < i < 100  # an interior minimum
    truth = minimize_scalar(objective, bounds=(grid[i - 1], grid[i + 1]), method="bounded",
                            options={"xatol": 1e-8})
    result = run_tuning(spec)
    # Within 0.15 % of Kθ's range; J(x* ± 0.15) exceeds J* by ~2e-4 relative.
    assert result.best_gains["kth"] == pytest.approx(truth.x, abs=0.15)
    assert result.best_objective == pytest.approx(truth.fun, rel=2e-4)
    assert result.best_objective >= truth.fun * (1 - 1e-9)
    assert {k: v for k, v in result.best_gains.items() if k != "kth"} == {k: v for k, v in thesis.items()
                                                                         if k != "kth"}


def test_diverging_populations_still_give_a_finite_result():
    # Ranges where most individuals blow up at dt = 1 ms.
    result = run_tuning(small_spec(controller="bsc", bounds={"k2": [5_000, 100_000]}, generations=3))
    assert np.isfinite(result.best_objective)
    assert all(np.isfinite([r.best, r.mean, r.worst]).all() for r in result.history)
    assert result.history[0].diverged > 0


def test_without_elitism_the_result_is_the_best_ever_evaluated():
    result = run_tuning(small_spec(elitism=0, generations=8))
    bests = [r.best for r in result.history]
    assert result.best_objective == min(bests)
    assert objective_of(result.spec, result.best_gains) == result.best_objective


def test_a_spec_without_seed_reports_the_seed_that_replays_it():
    spec = TuningSpec.parse({"controller": "bsc", "population": 6, "generations": 2,
                             "scenario": {"duration": 0.5}})
    first = run_tuning(spec)
    replay = run_tuning(spec.model_copy(update={"seed": first.seed}))
    assert history_values(replay) == history_values(first) and replay.best_gains == first.best_gains
