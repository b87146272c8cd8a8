"""Speed of a plug-in controller beside a built-in of similar arithmetic, measured in the same run.

The example plug-in `experiments/plugins/pd` (a kinematic PD law: the pose error, its rate and a two-channel
command) against BSC (the pose error, its rate, eqs. 4.36 and 4.49), both compiled into the same RK4 loop:
ns per step on the eight shape, series recorded, warm, interleaved so that both see the same load. The
installed plug-in is used when there is one; otherwise the repository's copy is registered for the
measurement as the loader would (checked, then registered) and removed afterwards.
"""

from __future__ import annotations

import importlib.util
import sys
import time
from dataclasses import replace

from wmrlab.core import SimulationSetup, controllers, simulate
from wmrlab.core.controllers.plugins import check
from wmrlab.core.trajectories import Eight
from wmrlab.paths import experiments_dir

PLUGIN = "pd"


def figures(quick: bool) -> list[dict]:
    added = PLUGIN not in controllers.names()
    if added:
        _register_example()
    try:
        return [_side_by_side(quick)]
    finally:
        if added:
            controllers.unregister(PLUGIN)


def _register_example() -> None:
    path = experiments_dir() / "plugins" / "pd" / "src" / "wmrlab_pd" / "__init__.py"
    spec = importlib.util.spec_from_file_location("wmrlab_pd", path)
    module = importlib.util.module_from_spec(spec)
    sys.modules["wmrlab_pd"] = module  # the generated loop imports the law by its module's name
    spec.loader.exec_module(module)
    controller = replace(module.CONTROLLER, source="experiments/plugins/pd (the repository's copy, not installed)")
    check(controller)
    controllers.register(controller)


def _per_step(setup: SimulationSetup, repeats: int) -> float:
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        simulate(setup)
        best = min(best, time.perf_counter() - start)
    return 1e9 * best / setup.steps


def _side_by_side(quick: bool) -> dict:
    built_in_name = controllers.thesis()[0].name  # BSC: eqs. 4.24, 4.32, 4.36, 4.46, 4.49
    plugin = SimulationSetup(PLUGIN, trajectory=Eight(), duration=10.0)
    built_in = SimulationSetup(built_in_name, trajectory=Eight(), duration=10.0)
    simulate(plugin), simulate(built_in)  # warm: compiled or loaded from the cache
    ours = floor = float("inf")
    for _ in range(5 if quick else 20):
        ours = min(ours, _per_step(plugin, 3))
        floor = min(floor, _per_step(built_in, 3))
    source = controllers.get(PLUGIN).source
    return {"name": f"RK4 step, plug-in {PLUGIN!r} beside built-in {built_in_name!r}, eight shape, series recorded",
            "value": ours, "unit": "ns/step", "baseline": floor, "ratio": ours / floor,
            "note": f"target <= 1.5x; plug-in from {source}; both laws compiled into the same RK4 loop"}
