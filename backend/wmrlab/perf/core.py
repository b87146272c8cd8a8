"""Speed of the simulation core, each figure beside a baseline measured in this run.

- RK4 step cost of BSC+NPID on the eight shape, series recorded, warm; baseline: `minimal_loop`, the same
  arithmetic as one allocation-free compiled loop with the model hard-coded (its series equals the kernel's).
- The thesis's GA budget, 900 simulations of 5 s at 1 ms in 30 batches of 30 through `simulate_batch`;
  baseline: the same simulations one `simulate` call at a time (a generation measured, extrapolated to 900).
- Cold start: importing the core, the first simulation and the first batch in a fresh process with the numba
  cache as it is (warm: the controller's generated loop is loaded, not compiled); baseline: a fresh process
  importing numpy, scipy and numba, the floor of any such process. Without `quick`, also the compilation from
  an empty cache (numba's and the generated loops' directory).

The figures against the test oracles (the monolithic kernel the specialised loops replaced, scipy's `solve_ivp`
twin of the model) are `scripts/bench_oracles.py`, run from a checkout.

Ratios are value / baseline: the core's cost as a multiple of the baseline's (< 1: the core is faster).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
from dataclasses import astuple, replace

import numba
import numpy as np

from wmrlab.perf.minimal_loop import minimal_npid_loop
from wmrlab.core import SimulationSetup, simulate, simulate_batch
from wmrlab.core.controllers import bsc_npid
from wmrlab.core.gains import gain_names, gains_matrix, gains_vector, thesis_gains
from wmrlab.core.simulate import reference_table
from wmrlab.core.trajectories import Eight

NPID = bsc_npid.CONTROLLER.name  # the thesis's headline controller
GA_POPULATION, GA_GENERATIONS = 30, 30  # Table 4.1: 900 simulations
GA_DURATION = 5.0  # s

_COLD_START = f"""
import json, time
start = time.perf_counter()
import numpy as np
from wmrlab.core import SimulationSetup, simulate, simulate_batch
from wmrlab.core.gains import gain_names, gains_matrix, gains_vector, thesis_gains
from wmrlab.core.trajectories import Eight
imported = time.perf_counter()
setup = SimulationSetup("{NPID}", trajectory=Eight(), duration=1.0)
simulate(setup)
simulated = time.perf_counter()
simulate_batch(setup, np.tile(gains_vector(thesis_gains("{NPID}")), (2, 1)))
batched = time.perf_counter()
print(json.dumps({{"import": imported - start, "simulate": simulated - imported,
                  "batch": batched - simulated}}))
"""
_IMPORT_FLOOR = "import time; start = time.perf_counter(); import numpy, scipy, numba; " \
                "print(time.perf_counter() - start)"


def figures(quick: bool) -> list[dict]:
    return [*_step_cost(quick), *_ga_budget(quick), *_cold_start(quick)]


def _best(run, repeats: int) -> float:
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        run()
        best = min(best, time.perf_counter() - start)
    return best


def _step_cost(quick: bool) -> list[dict]:
    setup = SimulationSetup(NPID, trajectory=Eight(), duration=10.0)
    ref = reference_table(setup.trajectory, setup.dt, setup.steps)
    gains = gains_vector(setup.gains)
    floor_series = np.empty((setup.steps + 1, 18))

    result = simulate(setup)  # warm: compiled or loaded from the cache, reference table cached
    minimal_npid_loop(ref, setup.dt, setup.steps, gains, floor_series)
    difference = float(np.abs(result.series - floor_series).max())
    ours = floor = float("inf")
    for _ in range(5 if quick else 20):  # interleaved, so all see the same machine load
        ours = min(ours, _best(lambda: simulate(setup), 3))
        floor = min(floor, _best(lambda: minimal_npid_loop(ref, setup.dt, setup.steps, gains, floor_series),
                                 3))
    per_step, floor_per_step = (1e9 * t / setup.steps for t in (ours, floor))
    return [{"name": "RK4 step, BSC+NPID, eight shape, series recorded", "value": per_step, "unit": "ns/step",
             "baseline": floor_per_step, "ratio": per_step / floor_per_step,
             "note": f"target <= 2x; a 10-s run takes {1e3 * ours:.1f} ms warm, through simulate(); baseline: "
                     f"allocation-free njit loop, model hard-coded, same series "
                     f"(max difference {difference:.1e})"}]


def _population(rng: np.random.Generator) -> np.ndarray:
    """Table 5.1's gains spread by ±20 %: a population that tracks, as a GA's does after a few generations."""
    base = np.array(astuple(thesis_gains(NPID)))
    return gains_matrix(NPID, base * rng.uniform(0.8, 1.2, size=(GA_POPULATION, base.size)))


def _ga_budget(quick: bool) -> list[dict]:
    setup = SimulationSetup(NPID, trajectory=Eight(), duration=GA_DURATION)
    rng = np.random.default_rng(2022)
    populations = [_population(rng) for _ in range(GA_GENERATIONS)]
    simulate_batch(setup, populations[0])  # warm

    def budget():
        for rows in populations:
            simulate_batch(setup, rows)

    ours = _best(budget, 1 if quick else 3)
    threads = numba.get_num_threads()
    numba.set_num_threads(1)  # the same budget on one core, to show how much the machine's load left us
    try:
        serial = _best(budget, 1)
    finally:
        numba.set_num_threads(threads)
    gains_cls, n_gains = type(setup.gains), len(gain_names(NPID))
    one_by_one = [replace(setup, gains=gains_cls(*row[:n_gains])) for row in populations[0]]
    simulate(one_by_one[0])  # warm
    per_simulation = _best(lambda: [simulate(s) for s in one_by_one], 1 if quick else 3) / GA_POPULATION
    baseline = per_simulation * GA_POPULATION * GA_GENERATIONS
    return [{"name": "GA budget: 900 simulations of 5 s at 1 ms (30 batches of 30)", "value": ours,
             "unit": "s", "baseline": baseline, "ratio": ours / baseline,
             "note": f"target <= 1.5 s on 2 cores; {threads} numba threads, {1e3 * ours / 900:.2f} ms per "
                     f"simulation ({serial:.2f} s on 1 thread: {serial / ours:.2f}x parallel speed-up); "
                     f"baseline: one simulate() call per individual, a generation measured and "
                     f"extrapolated to 900"}]


def _fresh_process(code: str, env: dict | None = None) -> str:
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600,
                          env={**os.environ, **(env or {})})
    if done.returncode != 0:
        raise RuntimeError(f"benchmark subprocess failed: {done.stderr.strip().splitlines()[-1:]}")
    return done.stdout.strip().splitlines()[-1]


def _cold_start(quick: bool) -> list[dict]:
    floor = min(float(_fresh_process(_IMPORT_FLOOR)) for _ in range(1 if quick else 3))
    runs = [json.loads(_fresh_process(_COLD_START)) for _ in range(1 if quick else 3)]
    cold = min(runs, key=lambda r: sum(r.values()))
    total = sum(cold.values())
    out = [{"name": "cold start: import, first simulate and first batch in a fresh process", "value": total,
            "unit": "s", "baseline": floor, "ratio": total / floor,
            "note": f"numba cache as found; import {cold['import']:.2f} s, "
                    f"simulate {cold['simulate']:.2f} s, "
                    f"batch {cold['batch']:.2f} s; baseline: a fresh process importing numpy, scipy, numba"}]
    if not quick:
        with tempfile.TemporaryDirectory() as empty:
            compiled = json.loads(_fresh_process(_COLD_START, {"NUMBA_CACHE_DIR": empty,
                                                               "WMRLAB_KERNEL_DIR": f"{empty}/kernels"}))
        compile_time = sum(compiled.values())
        out.append({"name": "cold start with an empty numba cache (compilation)", "value": compile_time,
                    "unit": "s", "baseline": total, "ratio": compile_time / total,
                    "note": f"simulate {compiled['simulate']:.1f} s, batch {compiled['batch']:.1f} s to "
                            f"compile; paid once per installation, then loaded from the cache; baseline: the "
                            f"warm-cache cold start"})
    return out
