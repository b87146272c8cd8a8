"""Controllers off the lab: the cost of one control instant, beside this run's baselines.

- ns per `SteppingController.step` (BSC+NPID at 250 Hz: the compiled discrete law and computed torque called
  from Python), against the same law exported to C (`wmrlab export controller --language c`), compiled with the
  system C compiler at -O2 and stepped in a C loop; the C figure is left out (its note says why) without a C
  compiler.
- A 10-s run of a controller whose law runs in Python (BSC stepped from Python through the runtime, 250 Hz)
  against the same run in the compiled realistic loop: what "outside the compiled loop" costs.
"""

from __future__ import annotations

import shutil
import subprocess
import tempfile
import time
from dataclasses import asdict, replace
from pathlib import Path

from wmrlab.core import SimulationSetup, controllers, simulate
from wmrlab.core.control_rate import SampledControl
from wmrlab.core.controllers.python_law import python_controller
from wmrlab.core.robot import RobotParams
from wmrlab.core.runtime import SteppingController
from wmrlab.core.trajectories import Eight

RATE = 250.0
NPID, BSC = controllers.thesis()[2].name, controllers.thesis()[0].name
_POSE, _VELOCITY = (0.02, -0.01, 2.4), (0.1, 0.05)
_REFERENCE = (0.0, 0.0, 2.356194490192345, 1.4142135623730951, 0.0, 0.0, -0.015)

_BENCH_C = r"""
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <time.h>
#include "wmr_controller.h"

int main(void) {
    double state[32], pose[3] = {%(pose)s}, velocity[2] = {%(velocity)s}, reference[7] = {%(reference)s}, out[2];
    double checksum = 0.0;
    long i, n = %(steps)dL;
    struct timespec start, end;
    if (wmr_controller_size() > sizeof state) return 2;
    wmr_controller_init(state);
    clock_gettime(CLOCK_MONOTONIC, &start);
    for (i = 0; i < n; ++i) {
        pose[0] += 1e-9;  /* a new measurement each call */
        wmr_controller_step(state, (double)i * WMR_PERIOD, pose, velocity, reference, out);
        checksum += out[0];
    }
    clock_gettime(CLOCK_MONOTONIC, &end);
    printf("%%.6f %%g\n", ((end.tv_sec - start.tv_sec) * 1e9 + (end.tv_nsec - start.tv_nsec)) / n, checksum);
    return 0;
}
"""


class _SteppedBSC:
    """BSC's compiled law stepped from Python: a Python-level controller for the figure."""

    def __init__(self, setup):
        bsc = controllers.get(BSC)
        self.runtime = SteppingController(replace(setup, controller=BSC, gains=bsc.gains_type(**asdict(setup.gains))))

    def reset(self) -> None:
        self.runtime.reset()

    def step(self, t, pose, velocity, reference):
        out = self.runtime.step(t, pose, velocity, reference)
        self.command = self.runtime.command
        return out


PYTHON_BSC = python_controller(name="perf_python_bsc", label="BSC stepped from Python", colour="#333333",
                               gains=controllers.get(BSC).gains, make=_SteppedBSC, equations=("eq. 4.36",))


def figures(quick: bool) -> list[dict]:
    runtime_ns, c_ns, c_note = _step_costs(quick)
    python_run, compiled_run = _python_level_run(quick)
    step = {"name": "Stepping runtime: one BSC+NPID control instant from Python", "value": runtime_ns, "unit": "ns",
            "note": "SteppingController.step: the compiled sampled law and computed torque"}
    if c_ns is not None:
        step |= {"baseline": c_ns, "ratio": runtime_ns / c_ns, "note": step["note"] + "; baseline: the C export"}
    c_figure = {"name": "C export: one BSC+NPID control instant (cc -O2)", "value": c_ns if c_ns is not None
                else float("nan"), "unit": "ns", "note": c_note}
    run = {"name": "Python-level controller: 10-s run at 250 Hz (BSC stepped from Python)", "value": python_run,
           "unit": "s", "baseline": compiled_run, "ratio": python_run / compiled_run,
           "note": "baseline: the same run of the compiled BSC in the realistic loop"}
    return [step, c_figure, run]


def _setup(name: str) -> SimulationSetup:
    return SimulationSetup(name, trajectory=Eight(), duration=10.0, initial_pose=_POSE,
                           robot=RobotParams(torque_limit=1000.0), control=SampledControl(RATE))


def _step_costs(quick: bool) -> tuple[float, float | None, str]:
    runtime = SteppingController(_setup(NPID))
    steps = 20_000 if quick else 200_000
    runtime.step(0.0, _POSE, _VELOCITY, _REFERENCE)  # compiled on first call
    best = float("inf")
    for _ in range(3):
        pose = list(_POSE)
        start = time.perf_counter()
        for i in range(steps):
            pose[0] += 1e-9
            runtime.step(i * runtime.period, pose, _VELOCITY, _REFERENCE)
        best = min(best, (time.perf_counter() - start) / steps * 1e9)
    c_ns, note = _c_step(runtime, steps * 50)
    return best, c_ns, note


def _c_step(runtime: SteppingController, steps: int) -> tuple[float | None, str]:
    from wmrlab.deploy.c_export import export_c

    compiler = next((shutil.which(c) for c in ("cc", "gcc", "clang") if shutil.which(c)), None)
    if compiler is None:
        return None, "not measured: no C compiler (cc, gcc or clang) on PATH"
    with tempfile.TemporaryDirectory() as directory:
        folder = Path(directory)
        for name, text in export_c(runtime).files().items():
            (folder / name).write_text(text)
        numbers = {"pose": ", ".join(map(repr, _POSE)), "velocity": ", ".join(map(repr, _VELOCITY)),
                   "reference": ", ".join(map(repr, _REFERENCE)), "steps": steps}
        (folder / "bench.c").write_text(_BENCH_C % numbers)
        binary = folder / "bench"
        subprocess.run([compiler, "-std=c99", "-O2", "-o", str(binary), str(folder / "bench.c"),
                        str(folder / "wmr_controller.c"), "-lm"], check=True, capture_output=True)
        best = min(float(subprocess.run([str(binary)], check=True, capture_output=True, text=True).stdout.split()[0])
                   for _ in range(3))
    return best, f"{steps:,} calls in a C loop; {Path(compiler).name} -std=c99 -O2"


def _python_level_run(quick: bool) -> tuple[float, float]:
    registered = PYTHON_BSC.name in controllers.names()
    if not registered:
        controllers.register(PYTHON_BSC)
    try:
        python, compiled = _setup(PYTHON_BSC.name), _setup(BSC)
        if quick:
            python, compiled = replace(python, duration=2.0), replace(compiled, duration=2.0)
        simulate(python), simulate(compiled)  # warm
        best = [float("inf"), float("inf")]
        for _ in range(3):
            for i, setup in enumerate((python, compiled)):
                start = time.perf_counter()
                simulate(setup)
                best[i] = min(best[i], time.perf_counter() - start)
        return best[0], best[1]
    finally:
        if not registered:
            controllers.unregister(PYTHON_BSC.name)
