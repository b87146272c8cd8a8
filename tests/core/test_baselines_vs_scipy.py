"""The literature baselines' compiled laws against their independent twins (`reference_ode_baselines`).

Two checks: the law and the twin's command agree at random states (to rounding, or to the twin's central
differences for the linear law's gain rates), and whole runs of the compiled RK4 kernel agree with the twin
integrated by scipy's DOP853. Tolerances: the smooth laws agree within 1e-5 relative in RMS and ITAE at
dt = 1 ms as the thesis controllers do; the sliding-mode law's saturations are kinked functions of the
state, where fixed-step RK4 drops order, so its runs are also checked to converge as dt halves.
"""

import math
from dataclasses import replace

import numpy as np
import pytest

from tests.core.cross_check import RMS_AND_ITAE, assert_rms_and_itae_agree, paired_runs, relative

from wmrlab.core import SimulationSetup, controllers, simulate
from tests.oracles.reference_ode_baselines import COMMANDS, BaselineClosedLoop, simulate_baseline_reference
from tests.oracles.reference_ode import reference_at
from wmrlab.core.robot import RobotParams
from wmrlab.core.setup import Disturbance
from wmrlab.core.simulate import CHANNELS, kernel_parameters
from wmrlab.core.gains import gains_vector
from wmrlab.core.trajectories import Circle, Eight, Formula, Linear

PI = math.pi
BASELINES = ("feedback_linearization", "linear_feedback", "sliding_mode")

SMOOTH = {
    "fl-linear-offset": SimulationSetup("feedback_linearization", trajectory=Linear(), duration=4.0,
                                        initial_pose=(2.0, 1.0, PI / 2)),
    "fl-eight-disturbed-text": SimulationSetup("feedback_linearization", trajectory=Eight(), duration=4.0,
                                               initial_pose=(1.0, 2.0, PI / 2), dynamics="text",
                                               disturbance=Disturbance(4.0, 2.0)),
    "fl-circle-plant": SimulationSetup("feedback_linearization", trajectory=Circle(), duration=4.0,
                                       initial_pose=(0.2, -0.4, 0.3),
                                       plant=RobotParams(mass=140.0, inertia=17.0, com_offset=0.12)),
    "lf-eight-disturbed": SimulationSetup("linear_feedback", trajectory=Eight(), duration=4.0,
                                          initial_pose=(1.0, 2.0, PI / 2), disturbance=Disturbance(4.0, 2.0)),
    "lf-formula-text": SimulationSetup("linear_feedback", trajectory=Formula("3*sin(t/4)", "t**2/10 + exp(-t)"),
                                       duration=4.0, initial_pose=(0.1, 0.9, 0.5), dynamics="text"),
}

# Table 5.4's start with the GA's gains (b = K_v = K_ω = 100): the first instants ask for |ω| of ~200 rad/s,
# which RK4 at 1 ms follows to ~1e-5 in ITAE; halving dt divides the disagreement by ~16 (fourth order).
FAST_START = SimulationSetup("linear_feedback", trajectory=Linear(), duration=4.0, initial_pose=(2.0, 1.0, PI / 2))

KINKED = {
    "sm-linear-offset": SimulationSetup("sliding_mode", trajectory=Linear(), duration=3.0,
                                        initial_pose=(2.0, 1.0, PI / 2)),
    "sm-eight-plant": SimulationSetup("sliding_mode", trajectory=Eight(), duration=3.0,
                                      initial_pose=(0.3, -0.2, 0.1),
                                      plant=RobotParams(mass=132.0, com_offset=0.11),
                                      disturbance=Disturbance(4.0, 2.0)),
}


@pytest.mark.parametrize("name", BASELINES)
def test_law_and_twin_agree_at_random_states(name):
    """The compiled law called as Python against the twin's command: same u and w_c at 200 states."""
    rng = np.random.default_rng(12)
    setup = SimulationSetup(name, trajectory=Eight(), duration=1.0)
    loop = BaselineClosedLoop(setup)
    law = controllers.get(name).law
    G, P = gains_vector(setup.gains), kernel_parameters(setup)
    for _ in range(200):
        t = rng.uniform(0.0, 60.0)
        reference = reference_at(setup.trajectory, t)
        s = np.zeros(9)
        s[:3] = np.array(reference[:3]) + rng.normal(0.0, [0.5, 0.5, 0.6])
        s[3:5] = np.array(reference[3:5]) + rng.normal(0.0, 0.5, 2)
        u_v, u_w, v_c, w_c = law(t, *s, *reference, G, P)[:4]
        u, command = COMMANDS[name](loop, t, s, reference)
        scale = 1.0 + np.abs(u).max()
        np.testing.assert_allclose([u_v, u_w], u, rtol=0, atol=1e-7 * scale)
        np.testing.assert_allclose([v_c, w_c], command, rtol=0, atol=1e-9 * (1.0 + np.abs(command).max()))


@pytest.fixture(scope="module")
def runs():
    return paired_runs(simulate_baseline_reference)


@pytest.mark.parametrize("name", SMOOTH)
def test_rms_and_itae_agree_within_1e_5(runs, name):
    kernel, (_, reference) = runs(name, SMOOTH[name])
    assert_rms_and_itae_agree(kernel, reference, SMOOTH[name].steps)


@pytest.mark.parametrize("name", SMOOTH)
def test_trajectories_agree_sample_by_sample(runs, name):
    kernel, (series, _) = runs(name, SMOOTH[name])
    columns = [CHANNELS.index(c) for c in ("x", "y", "theta", "e_x", "e_y", "v_c", "omega_c", "tau_r")]
    scale = np.abs(series[:, columns]).max(axis=0)
    np.testing.assert_allclose(kernel.series[:, columns] / scale, series[:, columns] / scale, atol=3e-4, rtol=0)


def test_fast_start_agrees_at_fourth_order():
    errors = []
    for dt in (1e-3, 5e-4):
        setup = replace(FAST_START, dt=dt)
        kernel, (_, reference) = simulate(setup), simulate_baseline_reference(setup)
        errors.append(max(relative(kernel.metrics.as_dict(), reference.as_dict(), RMS_AND_ITAE).values()))
    assert errors[0] < 1e-4
    assert errors[1] < errors[0] / 8, errors


@pytest.mark.parametrize("name", KINKED)
def test_sliding_mode_runs_agree_and_converge_as_dt_halves(name):
    errors = []
    for dt in (1e-3, 5e-4):
        setup = replace(KINKED[name], dt=dt)
        kernel = simulate(setup).metrics
        reference = simulate_baseline_reference(setup)[1]
        assert not kernel.diverged and not reference.diverged
        errors.append(max(relative(kernel.as_dict(), reference.as_dict(), RMS_AND_ITAE).values()))
    assert errors[0] < 1e-3, errors
    assert errors[1] < 1e-5 or errors[1] < 0.7 * errors[0], errors
