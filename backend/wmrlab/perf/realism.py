"""Speed of the realism layers and of the compiled reference, each figure beside a baseline of this run.

- A whole single simulation — the reference built afresh (cache cleared; a run beyond the table cache takes it
  a span at a time, `simulate._simulate_in_spans`), the loop, the series — against the loop alone on a
  prebuilt table, BSC+NPID on the eight and the linear shape, at durations from 1 s to 2,000 s (target: within
  1.3x); the note gives what the compiled table alone and the NumPy profile over the whole horizon
  (`reference_profile`) cost.
- The RK4 step with every realism layer on (200 Hz control with a one-sample delay, 4096-tick encoders, pose
  noise, DC motors) and with continuous control driving DC motors, against the plain model (target: within 2x).
"""

from __future__ import annotations

import time
from dataclasses import replace

import numpy as np

from wmrlab.core import SimulationSetup, kernel, simulate
from wmrlab.core.controllers import bsc_npid
from wmrlab.core.control_rate import SampledControl
from wmrlab.core.gains import gains_vector
from wmrlab.core.motor import Actuator
from wmrlab.core.sensors import Sensors
from wmrlab.core.specialise import kernel_for
from wmrlab.core.trajectories import Eight, Linear, reference_profile

NPID = bsc_npid.CONTROLLER.name  # the thesis's headline controller
_DURATIONS = (1.0, 10.0, 100.0, 1000.0, 2000.0)
_QUICK_DURATIONS = (1.0, 10.0, 100.0)


def figures(quick: bool) -> list[dict]:
    return [*_whole_simulation(quick), *_layer_cost(quick)]


def _simulate_module():
    import importlib

    return importlib.import_module("wmrlab.core.simulate")


def _whole_simulation(quick: bool) -> list[dict]:
    module = _simulate_module()
    out = []
    for shape in (Eight(), Linear()):
        for duration in _QUICK_DURATIONS if quick else _DURATIONS:
            out.append(_whole_against_loop(module, SimulationSetup(NPID, trajectory=shape, duration=duration),
                                           quick))
    return out


def _whole_against_loop(module, setup: SimulationSetup, quick: bool) -> dict:
    """simulate() with the reference built afresh against the loop alone on a prebuilt table, interleaved."""
    n, duration = setup.steps, setup.duration
    # the best of at least five interleaved rounds: a shared machine's load moves single rounds by a fifth
    repeats = max(3 if quick else 5, int((20 if quick else 60) / duration))
    ref = module._build_reference_table(setup.trajectory, setup.dt, n)
    s0, G, P = module._initial_state(setup), gains_vector(setup.gains), module._parameters(setup)
    series, epose, metrics = np.empty((n + 1, kernel.N_CHANNELS)), np.empty(n + 1), np.empty(kernel.N_METRICS)
    loop_module = kernel_for(setup.controller)
    loop_module.run(s0, ref, G, P, series, True, epose, metrics)  # warm
    loop = whole = table = touch = np.inf
    for _ in range(repeats):  # interleaved, so all see the same machine load
        start = time.perf_counter()
        loop_module.run(s0, ref, G, P, series, True, epose, metrics)
        loop = min(loop, time.perf_counter() - start)
        module._cached_reference_table.cache_clear()
        start = time.perf_counter()
        simulate(setup)
        whole = min(whole, time.perf_counter() - start)
        start = time.perf_counter()
        module._build_reference_table(setup.trajectory, setup.dt, n)
        table = min(table, time.perf_counter() - start)
        start = time.perf_counter()
        _touch_fresh_memory(n)
        touch = min(touch, time.perf_counter() - start)
    del series, ref
    times = np.arange(2 * n + 1) * (0.5 * setup.dt)
    start = time.perf_counter()
    reference_profile(setup.trajectory, times)
    numpy_reference = time.perf_counter() - start
    shape = setup.trajectory.kind
    return {"name": f"whole simulation, BSC+NPID {shape}, {duration:g} s (reference, loop, series)",
            "value": 1e9 * whole / n, "unit": "ns/step", "baseline": 1e9 * loop / n, "ratio": whole / loop,
            "note": f"target <= 1.3x; best of {repeats} interleaved rounds; baseline: the loop alone on a prebuilt "
                    f"table; the compiled reference "
                    f"table alone costs {1e9 * table / n:.0f} ns/step, the NumPy profile over the whole "
                    f"horizon (reference_profile) {1e9 * numpy_reference / n:.0f} ns/step; writing once "
                    f"into fresh memory of the table's and the series' size costs {1e9 * touch / n:.0f} "
                    f"ns/step on this machine"}


def _touch_fresh_memory(n: int) -> None:
    """Allocate and fill arrays the size of a run's reference table and series: the first-touch cost."""
    np.empty((2 * n + 1, 7)).fill(0.0)
    np.empty((n + 1, kernel.N_CHANNELS)).fill(0.0)


def _layer_cost(quick: bool) -> list[dict]:
    plain = SimulationSetup(NPID, trajectory=Eight(), duration=10.0, initial_pose=(1.0, 2.0, np.pi / 2))
    every = replace(plain, control=SampledControl(200.0, delay=1), actuator=Actuator("dc_motor"),
                    sensors=Sensors(encoder_ticks=4096, pose_noise=(0.001, 0.001, 0.001)), seed=1)
    motors = replace(plain, actuator=Actuator("dc_motor"))
    for setup in (plain, every, motors):
        simulate(setup)  # warm: compiled or loaded, reference cached
    repeats = 3 if quick else 10
    best = {name: np.inf for name in ("plain", "every", "motors")}
    for _ in range(repeats):
        for name, setup in (("plain", plain), ("every", every), ("motors", motors)):
            start = time.perf_counter()
            simulate(setup)
            best[name] = min(best[name], time.perf_counter() - start)
    n = plain.steps
    base = 1e9 * best["plain"] / n
    return [{"name": "RK4 step, every realism layer on (200 Hz, delay 1, encoders, noise, DC motors)",
             "value": 1e9 * best["every"] / n, "unit": "ns/step", "baseline": base,
             "ratio": best["every"] / best["plain"],
             "note": "target <= 2x; baseline: the plain model (thesis kernel), BSC+NPID eight from [1, 2, pi/2], "
                     "10 s, series recorded"},
            {"name": "RK4 step, continuous control driving DC motors", "value": 1e9 * best["motors"] / n,
             "unit": "ns/step", "baseline": base, "ratio": best["motors"] / best["plain"],
             "note": "target <= 2x; the controller and the drive at every RK4 stage"}]
