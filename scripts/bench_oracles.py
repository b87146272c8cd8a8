"""Speed of the shipped core against the test oracles, from a checkout: `python scripts/bench_oracles.py`.

- One RK4 step through the specialised loop (the law inlined, `wmrlab.core.specialise`) against the monolithic
  kernel it replaced (`tests.oracles.monolithic_kernel`, choosing the law at run time), interleaved; the series
  must be identical.
- One simulation of the GA budget's scenario through `simulate_batch` against scipy's `solve_ivp` twin of the
  model (`tests.oracles.reference_ode`), extrapolated to the thesis's 900 simulations; their ITAE must agree.

Prints the figures as JSON, in the shape of `wmrlab bench --json`.
"""

from __future__ import annotations

import json
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))  # the checkout, for tests.oracles

from tests.oracles import monolithic_kernel  # noqa: E402
from tests.oracles.reference_ode import simulate_reference  # noqa: E402
from wmrlab.core import SimulationSetup, simulate, simulate_batch  # noqa: E402
from wmrlab.core.gains import gain_names  # noqa: E402
from wmrlab.core.trajectories import Eight  # noqa: E402
from wmrlab.perf.core import GA_DURATION, GA_GENERATIONS, GA_POPULATION, NPID, _best, _population  # noqa: E402

SCIPY_BASELINE = {"method": "RK45", "rtol": 1e-6, "atol": 1e-9}  # about RK4's accuracy at 1 ms


def specialised_against_monolithic(rounds: int = 20) -> dict:
    setup = SimulationSetup(NPID, trajectory=Eight(), duration=10.0)
    same = bool(np.array_equal(simulate(setup).series, monolithic_kernel.simulate_monolithic(setup)[0]))
    ours = old = float("inf")
    for _ in range(rounds):  # interleaved, so both see the same machine load
        ours = min(ours, _best(lambda: simulate(setup), 3))
        old = min(old, _best(lambda: monolithic_kernel.simulate_monolithic(setup)[0], 3))
    per_step, old_per_step = (1e9 * t / setup.steps for t in (ours, old))
    return {"name": "RK4 step, specialised loop vs the monolithic kernel", "value": per_step, "unit": "ns/step",
            "baseline": old_per_step, "ratio": per_step / old_per_step,
            "note": f"target <= 1.05x; series {'identical' if same else 'DIFFERENT'}"}


def batch_against_solve_ivp(measured: int = 3) -> dict:
    setup = SimulationSetup(NPID, trajectory=Eight(), duration=GA_DURATION)
    rows = _population(np.random.default_rng(2022))
    simulate_batch(setup, rows)  # warm
    ours = _best(lambda: simulate_batch(setup, rows), 3) / GA_POPULATION
    gains_cls, n_gains = type(setup.gains), len(gain_names(NPID))
    agreement, start = 0.0, time.perf_counter()
    for row in rows[:measured]:
        _, metrics = simulate_reference(replace(setup, gains=gains_cls(*row[:n_gains])), **SCIPY_BASELINE)
        batch_itae = simulate_batch(setup, row[None, :])["itae"][0]
        agreement = max(agreement, abs(batch_itae - metrics.itae) / metrics.itae)
    theirs = (time.perf_counter() - start) / measured
    budget = GA_POPULATION * GA_GENERATIONS
    return {"name": f"GA budget: {budget} simulations of {GA_DURATION:g} s at 1 ms vs solve_ivp",
            "value": ours * budget, "unit": "s", "baseline": theirs * budget, "ratio": ours / theirs,
            "note": f"baseline: solve_ivp {SCIPY_BASELINE['method']} (rtol {SCIPY_BASELINE['rtol']:g}) per "
                    f"simulation, {measured} measured and extrapolated; ITAE agrees within {agreement:.1e}"}


if __name__ == "__main__":
    print(json.dumps({"figures": [specialised_against_monolithic(), batch_against_solve_ivp()]}, indent=2))
