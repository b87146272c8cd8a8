"""The per-controller compiled loops: the same numbers as the monolithic kernel they replaced, bit for bit,
one generated module file per controller named by a hash of its sources, loaded again rather than rewritten."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from tests import throwaway_controller
from tests.oracles import monolithic_kernel
from wmrlab.core import Disturbance, RobotParams, SimulationSetup, controllers, simulate, simulate_batch
from wmrlab.core import kernel, specialise
from wmrlab.core.gains import gains_for, gains_vector
from wmrlab.core.metrics import Metrics
from tests.oracles.reference_ode import simulate_reference
from wmrlab.core.trajectories import Circle, Eight


def _setups():
    plant = RobotParams(mass=130.0, inertia=17.0, com_offset=0.12, torque_limit=60.0)
    for name in ("bsc", "bsc_pid", "bsc_npid"):
        base = SimulationSetup(name, trajectory=Eight(), duration=3.0, initial_pose=(0.3, -0.2, 0.4))
        yield base
        yield replace(base, dynamics="text", plant=plant, disturbance=Disturbance(5.0, 3.0), npid_delta=0.3,
                      derivative_filter=40.0, trajectory=Circle())


@pytest.mark.parametrize("setup", list(_setups()), ids=lambda s: f"{s.controller}-{s.dynamics}")
def test_each_specialised_loop_equals_the_monolithic_kernel_bit_for_bit(setup):
    series, metrics = monolithic_kernel.simulate_monolithic(setup)
    result = simulate(setup)
    assert np.array_equal(result.series, series)
    assert result.metrics == Metrics.from_vector(metrics)


def test_the_batch_path_equals_one_simulation_per_row():
    setup = SimulationSetup("bsc_npid", trajectory=Eight(), duration=1.0)
    rows = np.stack([gains_vector(gains_for("bsc_npid", kx=k)) for k in (10.0, 33.3095, 60.0)])
    batch = simulate_batch(setup, rows)
    for i, k in enumerate((10.0, 33.3095, 60.0)):
        assert batch.to_list()[i] == simulate(replace(setup, gains=gains_for("bsc_npid", kx=k))).metrics


def test_one_generated_module_per_controller_named_by_its_sources_and_reused(tmp_path, monkeypatch):
    monkeypatch.setenv("WMRLAB_KERNEL_DIR", str(tmp_path))
    sources = {c.name: specialise.generated_source(c) for c in controllers.thesis()}
    assert len(set(sources.values())) == 3
    for name, source in sources.items():
        # the law is imported by module and qualified name, the loop is kernel.py's
        assert f"importlib.import_module('wmrlab.core.controllers.{name}')" in source
        assert kernel.LOOP_START not in source and "def run(s0, ref, G, P" in source
    module = specialise._load("bsc", "0123456789abcdef", sources["bsc"])
    path = tmp_path / "kernel_bsc_0123456789abcdef.py"
    assert module.__file__ == str(path) and path.read_text() == sources["bsc"]
    stamp = path.stat().st_mtime_ns
    specialise._load("bsc", "0123456789abcdef", sources["bsc"])
    assert path.stat().st_mtime_ns == stamp  # not rewritten: numba's cache keys on the file's stamp


def test_a_controller_registered_at_run_time_gets_its_own_loop_checked_against_the_scipy_twin_of_bsc():
    with throwaway_controller.registered() as controller:
        setup = SimulationSetup(controller.name, trajectory=Eight(), duration=2.0, initial_pose=(0.2, 0.1, 0.3))
        mine = simulate(setup)
        assert specialise.kernel_for(controller.name) is not specialise.kernel_for("bsc")
        # BSC with K_θ = 0 is the throwaway's law: the BSC loop with kth = 0 must give the same series
        gains = {f: getattr(setup.gains, f) for f in controller.gain_names}
        bsc = simulate(replace(setup, controller="bsc", gains=gains_for("bsc", kth=0.0, **gains)))
        np.testing.assert_allclose(mine.series, bsc.series, rtol=0, atol=1e-12)
        _, reference = simulate_reference(replace(setup, controller="bsc", gains=gains_for("bsc", kth=0.0, **gains)))
        assert abs(mine.metrics.itae - reference.itae) / reference.itae < 1e-6
