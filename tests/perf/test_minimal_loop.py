"""The step-cost floor of `wmrlab bench` does the kernel's work: the same series, sample for sample."""

import numpy as np
import pytest

from wmrlab.perf.minimal_loop import minimal_npid_loop
from wmrlab.core import SimulationSetup, simulate
from wmrlab.core.gains import gains_vector
from wmrlab.core.simulate import reference_table
from wmrlab.core.trajectories import Circle, Eight


@pytest.mark.parametrize("trajectory", [Eight(), Circle()], ids=repr)
def test_minimal_loop_reproduces_the_kernel_series(trajectory):
    setup = SimulationSetup("bsc_npid", trajectory=trajectory, duration=3.0)
    ref = reference_table(setup.trajectory, setup.dt, setup.steps)
    series = np.empty((setup.steps + 1, 18))
    assert minimal_npid_loop(ref, setup.dt, setup.steps, gains_vector(setup.gains), series) == setup.steps + 1
    np.testing.assert_allclose(series, simulate(setup).series, rtol=1e-12, atol=1e-12)
