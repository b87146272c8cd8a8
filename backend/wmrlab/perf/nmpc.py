"""NMPC (`controller = "nmpc"`) on issue 30's case, beside the physical bound and real time.

The thesis robot under τ_max = 20.45 N·m per wheel, its controller at 50 Hz, the linear reference from rest,
10 s, NMPC with its default settings:
- RMS e_pose (target ≤ 0.48 m) beside the physical bound (`wmrlab.core.physical_bound`, 0.304 m);
- the wall time of the run against the 10 s it simulates (target: within real time; goal 10× faster), the note
  giving what its solves took of it and its CPU time; timed after a 0.1-s run of the same setup, which loads (or
  compiles) the loop's kernels once per process;
- the solve time per control instant, median and worst, against the 20-ms control period.
Without `--quick` also the same case with Table 3.1's DC motors (their voltage limit binds during the chase).
"""

from __future__ import annotations

import os
import time
from dataclasses import replace

import numpy as np

from wmrlab.core import SimulationSetup, simulate
from wmrlab.core.control_rate import SampledControl
from wmrlab.core.controllers.nmpc import CONTROLLER, recording_laws
from wmrlab.core.motor import Actuator
from wmrlab.core.physical_bound import physical_bound
from wmrlab.scenario import robots

RATE = 50.0  # Hz
TARGET_EPOSE = 0.48  # m
WARM_UP = 0.1  # s: a short run of the same setup before the timed one


def case() -> SimulationSetup:
    """Issue 30's case: the thesis robot (τ_max 20.45 N·m), 50 Hz, linear reference from rest, 10 s."""
    return SimulationSetup(CONTROLLER.name, duration=10.0, robot=robots.get("thesis").robot,
                           control=SampledControl(RATE))


def figures(quick: bool) -> list[dict]:
    setup = case()
    out = _run_figures(setup, "")
    if not quick:
        out += _run_figures(replace(setup, actuator=Actuator(type="dc_motor")), ", DC motors")[:1]
    return out


def _run_figures(setup: SimulationSetup, label: str) -> list[dict]:
    warm_up = time.perf_counter()
    simulate(replace(setup, duration=WARM_UP))  # the loop's kernels loaded or compiled, once per process
    warm_up = time.perf_counter() - warm_up
    with recording_laws() as laws:
        start, cpu = time.perf_counter(), time.process_time()
        run = simulate(setup)
        wall, cpu = time.perf_counter() - start, time.process_time() - cpu
    solves = np.array(laws[-1].solver.solve_times)
    bound = physical_bound(setup).rms_epose
    rms, period = run.metrics.rms_epose, 1.0 / RATE
    what = f"NMPC, thesis robot τ_max 20.45 N·m{label}, {RATE:g} Hz, linear from rest, 10 s"
    met = "met" if rms <= TARGET_EPOSE else "not met"
    accuracy = f"target ≤ {TARGET_EPOSE:g} m: {met}" if not label else \
        "the motors' voltage limit binds in the chase (no target)"
    timing = (f"{len(solves)} solves took {solves.sum():.2f} s of it, the rest is the Python-level loop "
              f"(plant, drive, recording); CPU time {cpu:.2f} s, load average {os.getloadavg()[0]:.1f}; after a "
              f"{WARM_UP:g}-s warm-up run ({warm_up:.2f} s: the loop's kernels loaded once per process); "
              "target within real time (ratio ≤ 1), goal ≤ 0.1")
    worst = (f"worst {1e3 * solves.max():.1f} ms ({solves.max() / period:.2f}× the period), "
             f"{laws[-1].solver.failures} solves short of IPOPT's tolerance")
    median = float(np.median(solves))
    return [
        {"name": f"{what}: RMS e_pose beside the physical bound", "value": rms, "unit": "m",
         "baseline": bound, "ratio": rms / bound, "note": accuracy},
        {"name": f"{what}: wall time of the run beside the 10 s it simulates", "value": wall, "unit": "s",
         "baseline": setup.duration, "ratio": wall / setup.duration, "note": timing},
        {"name": f"{what}: solve time per control instant, median (worst {1e3 * solves.max():.1f} ms)",
         "value": 1e3 * median, "unit": "ms", "baseline": 1e3 * period, "ratio": median / period, "note": worst},
    ]
