"""`warm_kernels` leaves nothing to compile for a worker's first job, the realistic ones included."""

from __future__ import annotations

import sys
from dataclasses import replace

import pytest

from wmrlab.core import controllers, specialise
from wmrlab.core.control_rate import SampledControl
from wmrlab.core.ensemble import simulate_ensemble
from wmrlab.core.gains import gains_vector
from wmrlab.core.motor import Actuator
from wmrlab.core.sensors import Sensors
from wmrlab.core.setup import SimulationSetup
from wmrlab.core.simulate import simulate, simulate_batch
from wmrlab.core.trajectories import Eight

ENTRY_POINTS = ("run", "run_batch", "run_ensemble", "run_realistic", "run_realistic_batch",
                "run_realistic_ensemble")


@pytest.fixture
def fresh_loops(monkeypatch):
    """A process's state before its first job: no controller's loop module loaded yet (the files and numba's
    on-disk cache stay, as in a fresh worker)."""
    monkeypatch.setattr(specialise, "_loaded", {})
    for name in [n for n in sys.modules if n.startswith("wmrlab_kernel_")]:
        monkeypatch.setitem(sys.modules, name, sys.modules[name])


def _signatures(module) -> dict[str, int]:
    return {entry: len(getattr(module, entry).signatures) for entry in ENTRY_POINTS}


def _first_jobs(name: str) -> list[SimulationSetup]:
    """Jobs unlike the warm-up's setups: other durations, trajectory, rates and layers."""
    plain = SimulationSetup(name, trajectory=Eight(), duration=0.05, initial_pose=(0.2, -0.1, 0.3))
    return [plain,
            replace(plain, actuator=Actuator("dc_motor")),
            replace(plain, control=SampledControl(100.0, delay=2)),
            replace(plain, control=SampledControl(200.0), sensors=Sensors(encoder_ticks=1024),
                    actuator=Actuator("dc_motor", current_limit=3.0)),
            replace(plain, control=SampledControl(250.0), sensors=Sensors(pose_noise=(0.01, 0.01, 0.02)),
                    seed=7)]


@pytest.mark.parametrize("name", controllers.names()[:3])
def test_after_warm_kernels_the_first_jobs_compile_nothing(fresh_loops, name):
    assert all(count == 0 for count in _signatures(specialise.kernel_for(name)).values())
    specialise.warm_kernels((name,))
    module = specialise.kernel_for(name)
    warmed = _signatures(module)
    assert all(count > 0 for count in warmed.values()), warmed
    jobs = _first_jobs(name)
    for setup in jobs:
        simulate(setup)
        simulate_batch(setup, gains_vector(setup.gains)[None, :].repeat(2, axis=0))
    simulate_ensemble(jobs)
    simulate_ensemble(jobs[1:])
    assert _signatures(module) == warmed  # every job ran on what warm_kernels had compiled or loaded
