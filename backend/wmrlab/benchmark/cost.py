"""What a benchmark will cost before it runs: its tunings, simulations and simulated RK4 steps and, measured
here, the CPU time they will take.

    cost = benchmark_cost(spec, measure=True)
    cost["tunings"], cost["simulations"], cost["steps"], cost["cpu_seconds"]

A tuning spends `budget / population` batches; a batch costs its scenario's simulations (timed here: one
population of random gains within the bounds, through the tuning's own objective) plus its optimizer's own
work per batch (timed here: a tuning of two batches on the first scenario, less its simulations). The
estimate is Σ over the cells of batches × (simulations + optimizer), in CPU seconds of this machine as loaded
as it is now; W idle cores divide it by about W.
"""

from __future__ import annotations

import time
from collections import Counter

import numpy as np

from wmrlab.benchmark.spec import BenchmarkSpec


def benchmark_cost(spec: BenchmarkSpec, measure: bool = False) -> dict:
    """{tunings, simulations, steps, cpu_seconds, per_scenario: [{scenario, tunings, steps_per_simulation,
    seconds_per_batch}], per_optimizer: [{optimizer, seconds_per_batch}]}; the seconds None unless `measure`."""
    tunings = Counter(cell[1] for cell in spec.cells())
    batches = -(-spec.budget // spec.population)
    scenarios, steps = [], 0
    for scenario in spec.scenarios:
        tuning = _tuning(spec, scenario, spec.optimizer_names[0])
        per_simulation = tuning.work() // spec.budget
        steps += per_simulation * spec.budget * tunings[scenario]
        scenarios.append({"scenario": scenario, "tunings": tunings[scenario],
                          "steps_per_simulation": per_simulation,
                          "seconds_per_batch": _batch_seconds(tuning) if measure else None})
    optimizers = [{"optimizer": name, "seconds_per_batch": _optimizer_seconds(spec, name, scenarios[0])
                   if measure else None} for name in spec.optimizer_names]
    seconds = None
    if measure:
        per_optimizer = {o["optimizer"]: o["seconds_per_batch"] for o in optimizers}
        per_scenario = {s["scenario"]: s["seconds_per_batch"] for s in scenarios}
        seconds = batches * sum(per_scenario[c[1]] + per_optimizer.get(c[2], 0.0) for c in spec.cells())
    return {"tunings": spec.cell_count, "simulations": spec.cell_count * spec.budget, "steps": steps,
            "cpu_seconds": seconds, "per_scenario": scenarios, "per_optimizer": optimizers}


def _tuning(spec: BenchmarkSpec, scenario: str, optimizer: str):
    return spec.cell_spec(spec.controllers[0], scenario, optimizer, spec.first_seed)


def _batch_seconds(tuning, repeats: int = 2) -> float:
    """The fastest of `repeats` evaluations of a population of random gains (after an untimed one)."""
    from wmrlab.tuning.objective import PopulationObjective

    objective = PopulationObjective(tuning.controller, tuning.scenarios, tuning.objective)
    low, high = np.array(list(tuning.full_bounds().values()), dtype=float).T
    genes = np.random.default_rng(0).uniform(low, high, (tuning.population, len(low)))
    objective(genes)
    best = float("inf")
    for _ in range(repeats):
        start = time.process_time()
        objective(genes)
        best = min(best, time.process_time() - start)
    return best


def _optimizer_seconds(spec: BenchmarkSpec, optimizer: str, first: dict) -> float:
    """The optimizer's own CPU seconds per batch: a tuning of two batches on the first scenario, less them."""
    from wmrlab.tuning import run_tuning

    tuning = _tuning(spec, first["scenario"], optimizer)
    short = tuning.model_copy(update={"budget": 2 * spec.population})
    start = time.process_time()
    run_tuning(short)
    return max(0.0, (time.process_time() - start) / 2 - first["seconds_per_batch"])
