"""Figures of the GA tuning: the thesis's run end to end, cost per evaluation against pygad with a per-individual
`simulate` fitness of the same model (no batching), and the quality of the tuned gains over several seeds.

Every ratio is baseline / value, measured in this process (>1: wmrlab is faster or its objective lower).
"""

from __future__ import annotations

import statistics
import subprocess
import sys
import time
from dataclasses import replace

import numpy as np
import pygad

from wmrlab.core import simulate
from wmrlab.core.controllers import bsc_npid
from wmrlab.core.gains import CONTROLLER_LABELS, CONTROLLERS, gains_dict, thesis_gains
from wmrlab.paths import experiments_dir
from wmrlab.thesis.tuned import THESIS_RUNS
from wmrlab.tuning import run_tuning
from wmrlab.tuning.loading import load_tuning_spec
from wmrlab.tuning.objective import DIVERGED
from wmrlab.tuning.runner import objective_of



NPID = bsc_npid.CONTROLLER.name


def _thesis_spec(controller: str = NPID):
    return load_tuning_spec(experiments_dir() / "tuning" / f"{controller}.toml")


def cli_wall_time(repeats: int) -> float:
    """Best wall time of `wmrlab tune experiments/tuning/bsc_npid.toml --json -q` in a fresh interpreter."""
    path = experiments_dir() / "tuning" / f"{NPID}.toml"
    command = [sys.executable, "-c", "from wmrlab.cli.main import main; main()", "tune", str(path), "--json", "-q"]
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        subprocess.run(command, check=True, capture_output=True)
        best = min(best, time.perf_counter() - start)
    return best


def _baseline_per_evaluation(population: int, generations: int) -> tuple[float, int]:
    """Seconds per evaluation of pygad with one `simulate` call per individual (no batching)."""
    spec = _thesis_spec()
    scenario, _ = spec.scenarios[0]
    setup = scenario.to_setup()
    bounds = spec.full_bounds()
    gains_cls = CONTROLLERS[spec.controller]

    def fitness(ga, solution, index):
        gains = gains_cls(**dict(zip(spec.gene_names, map(float, solution))))
        metrics = simulate(replace(setup, gains=gains)).metrics
        return -(DIVERGED if metrics.diverged or not np.isfinite(metrics.itae) else metrics.itae)

    ga = pygad.GA(num_generations=generations, num_parents_mating=2, fitness_func=fitness,
                  sol_per_pop=population, num_genes=len(spec.gene_names), gene_type=float,
                  gene_space=[{"low": bounds[n][0], "high": bounds[n][1]} for n in spec.gene_names],
                  random_seed=1, suppress_warnings=True)
    start = time.perf_counter()
    ga.run()
    return (time.perf_counter() - start) / ga.num_fitness_evaluations, ga.num_fitness_evaluations


def _per_evaluation_figure(ours: float, quick: bool) -> dict:
    figure = {"name": "tune: time per evaluation", "value": 1e3 * ours, "unit": "ms"}
    base, evaluations = _baseline_per_evaluation(*((2, 1) if quick else (6, 2)))
    return {**figure, "baseline": 1e3 * base, "ratio": base / ours,
            "note": f"baseline: pygad, one simulate() per individual, {evaluations} evaluations"}


def _seed_study(controller: str, seeds: range) -> tuple[list[float], float]:
    """Best objective of the thesis's GA run for each seed, and the objective of the thesis's gains."""
    spec = _thesis_spec(controller)
    values = []
    for seed in seeds:
        values.append(run_tuning(spec.model_copy(update={"seed": seed})).best_objective)
    return values, objective_of(spec, gains_dict(thesis_gains(controller)))


def figures(quick: bool = False) -> list[dict]:
    spec = _thesis_spec()
    run_tuning(spec)  # loads the JIT cache
    start = time.perf_counter()
    result = run_tuning(spec)
    in_process = time.perf_counter() - start
    ours = in_process / result.evaluations
    out = [
        {"name": "tune: thesis GA, wmrlab tune end to end", "value": cli_wall_time(1 if quick else 3),
         "unit": "s", "note": "BSC+NPID 30×30, linear, 5 s, dt 1 ms; fresh interpreter, JIT cache warm; "
                               "target ≤ 3 s"},
        {"name": "tune: thesis GA in process", "value": in_process, "unit": "s",
         "note": f"{result.evaluations} evaluations"},
        _per_evaluation_figure(ours, quick),
        {"name": "tune: BSC+NPID tuned ITAE (seed 2022)", "value": result.best_objective, "unit": "",
         "baseline": objective_of(spec, gains_dict(thesis_gains(NPID))),
         "note": "baseline: Table 5.1's gains on the same scenario"},
    ]
    out[-1]["ratio"] = out[-1]["baseline"] / out[-1]["value"]
    if quick:
        return out
    seeds = range(5)
    for controller in THESIS_RUNS:
        values, thesis = _seed_study(controller, seeds)
        out.append({
            "name": f"tune: {CONTROLLER_LABELS[controller]} best ITAE over seeds 0–4", "value": min(values),
            "unit": "", "baseline": thesis, "ratio": thesis / min(values),
            "note": f"median {statistics.median(values):.5g}, worst {max(values):.5g}, spread "
                    f"{max(values) - min(values):.2g}; baseline: the thesis's gains",
        })
    return out
