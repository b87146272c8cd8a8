"""The compiled fixed-step RK4 kernel against the independent model of `reference_ode` under scipy's DOP853.

Tolerances, and why they differ by case:
- smooth closed loops: RMS errors and ITAE agree within 1e-5 relative at dt = 1 ms;
- BSC+PID: its derivative path makes a fast mode λ ≈ −(Kp1 + Kd1·N + N) ≈ −1060 s⁻¹ (λ·dt ≈ −1.06), which RK4
  resolves only to a few percent per step during the first ~20 ms; RMS and ITAE still agree within 1e-5,
  while the start-up-dominated control energy converges at fourth order as dt shrinks;
- starting metres off the reference: the first instants demand |ω| of ~190 rad/s, which RK4 at 1 ms follows
  to ~5e-5; at dt = 0.5 ms the agreement is within 1e-5 again (fourth-order convergence);
- torque saturation: the clipped torque is a kinked (or, where it switches between ±τ_max, discontinuous)
  function of the state, so fixed-step RK4 drops to first or second order there; the test checks that the
  disagreement shrinks when dt is halved.
"""

import math
from dataclasses import replace

import numpy as np
import pytest

from tests.core.cross_check import RMS_AND_ITAE, assert_rms_and_itae_agree, paired_runs, relative

from wmrlab.core import SimulationSetup, simulate
from tests.oracles.reference_ode import simulate_reference
from wmrlab.core.robot import RobotParams
from wmrlab.core.setup import Disturbance
from wmrlab.core.simulate import CHANNELS
from wmrlab.core.trajectories import Circle, Eight, Formula, Linear

PI = math.pi

SMOOTH = {
    "bsc-linear-offset": SimulationSetup("bsc", trajectory=Linear(), duration=4.0,
                                         initial_pose=(2.0, 1.0, PI / 2)),
    "bsc-eight-disturbed": SimulationSetup("bsc", trajectory=Eight(), duration=4.0,
                                           initial_pose=(1.0, 2.0, PI / 2),
                                           disturbance=Disturbance(4.0, 2.0)),
    "bsc-circle-plant": SimulationSetup("bsc", trajectory=Circle(), duration=4.0,
                                        initial_pose=(0.2, -0.4, 0.3),
                                        plant=RobotParams(mass=140.0, inertia=17.0, com_offset=0.12)),
    "bsc-formula-text": SimulationSetup("bsc", trajectory=Formula("3*sin(t/4)", "t**2/10 + exp(-t)"),
                                        duration=4.0, initial_pose=(0.1, 0.9, 0.5), dynamics="text"),
    "pid-linear": SimulationSetup("bsc_pid", trajectory=Linear(), duration=3.0),
    "pid-eight-offset": SimulationSetup("bsc_pid", trajectory=Eight(), duration=3.0,
                                        initial_pose=(3.0, 2.0, PI / 2)),
    "pid-circle-text": SimulationSetup("bsc_pid", trajectory=Circle(3.0, -0.4), duration=3.0, dynamics="text",
                                       initial_pose=(-0.5, 0.5, -0.5), initial_velocity=(0.5, 0.1)),
    "npid-linear-moving": SimulationSetup("bsc_npid", trajectory=Linear(0.5, -1.0), duration=4.0,
                                          initial_pose=(0.2, 0.3, -0.8), initial_velocity=(0.8, -0.2)),
    "npid-eight-disturbed": SimulationSetup("bsc_npid", trajectory=Eight(), duration=4.0,
                                            disturbance=Disturbance(10.0, 3.0)),
    "npid-circle-plant-text": SimulationSetup("bsc_npid", trajectory=Circle(), duration=4.0, dynamics="text",
                                              initial_pose=(0.5, 0.5, 2 * PI / 3), npid_delta=0.5,
                                              plant=RobotParams(mass=110.0, inertia=14.0, wheel_radius=0.14)),
}

# Table 5.5's start, 3 m off: the kinematic law asks for |ω| ≈ 190 rad/s in the first instants (K_y v_r e_y),
# the heading turns ~0.19 rad per 1-ms step and RK4's local error (|ω| dt)⁵/5! is ~2e-6 per step there.
LARGE_OFFSET = SimulationSetup("bsc_npid", trajectory=Linear(), duration=4.0,
                               initial_pose=(3.0, 0.0, 2 * PI / 3))

SATURATED = {
    # NPID under a limit switches between ±τ_max (bang-bang): first order
    "npid-linear-limit": SimulationSetup("bsc_npid", trajectory=Linear(), duration=3.0,
                                         initial_pose=(0.3, -0.2, 0.1), robot=RobotParams(torque_limit=60.0)),
    # BSC enters and leaves the limit (kinks): second order or better
    "bsc-formula-limit": SimulationSetup("bsc", trajectory=Formula("3*sin(t/4)", "t**2/10 + exp(-t)"),
                                         duration=3.0, initial_pose=(0.1, 0.9, 0.5),
                                         robot=RobotParams(torque_limit=80.0)),
}


@pytest.fixture(scope="module")
def runs():
    return paired_runs(simulate_reference)


@pytest.mark.parametrize("name", SMOOTH)
def test_rms_and_itae_agree_within_1e_5(runs, name):
    kernel, (_, reference) = runs(name, SMOOTH[name])
    assert_rms_and_itae_agree(kernel, reference, SMOOTH[name].steps)


@pytest.mark.parametrize("name", SMOOTH)
def test_trajectories_agree_sample_by_sample(runs, name):
    kernel, (series, _) = runs(name, SMOOTH[name])
    columns = [CHANNELS.index(c) for c in ("x", "y", "theta", "e_x", "e_y", "e_theta")]
    np.testing.assert_array_equal(kernel["t"], series[:, 0])
    np.testing.assert_allclose(kernel.series[:, columns], series[:, columns], atol=3e-4, rtol=0)
    np.testing.assert_allclose(kernel["x_r"], series[:, CHANNELS.index("x_r")], atol=1e-12)
    wrapped = np.angle(np.exp(1j * (kernel["theta_r"] - series[:, CHANNELS.index("theta_r")])))
    assert np.abs(wrapped).max() < 1e-12


@pytest.mark.parametrize("name", [n for n in SMOOTH if not n.startswith("pid")])
def test_other_metrics_agree_without_the_stiff_derivative_path(runs, name):
    kernel, (_, reference) = runs(name, SMOOTH[name])
    errors = relative(kernel.metrics.as_dict(), reference.as_dict(),
                       ("iae", "ise", "control_energy", "peak_torque", "peak_epose"))
    assert max(errors.values()) < 1e-4, errors
    assert kernel.metrics.peak_epose_time == pytest.approx(reference.peak_epose_time, abs=2e-3)


def test_large_offset_start_agrees_within_1e_5_at_half_the_step():
    errors = []
    for dt in (1e-3, 5e-4):
        setup = replace(LARGE_OFFSET, dt=dt)
        kernel, (_, reference) = simulate(setup), simulate_reference(setup)
        assert np.abs(kernel["omega"]).max() > 100.0  # the fast turn that limits RK4 at 1 ms
        errors.append(max(relative(kernel.metrics.as_dict(), reference.as_dict(), RMS_AND_ITAE).values()))
    assert errors[0] < 1e-4
    assert errors[1] < 1e-5
    assert errors[1] < errors[0] / 8, errors


@pytest.mark.parametrize("name", ["pid-linear", "pid-circle-text"])
def test_pid_control_energy_converges_at_fourth_order(name):
    """The energy, dominated by the first milliseconds, is where the fast mode shows: halving dt divides the
    disagreement by ~16, so it is RK4's truncation error and not a modelling difference."""
    errors = []
    for dt in (1e-3, 5e-4):
        setup = replace(SMOOTH[name], dt=dt, duration=1.0)
        kernel = simulate(setup).metrics.control_energy
        reference = simulate_reference(setup)[1].control_energy
        errors.append(abs(kernel - reference) / reference)
    assert errors[0] < 2e-2
    assert errors[1] < errors[0] / 8, errors


@pytest.mark.parametrize("name", SATURATED)
def test_saturated_runs_converge_as_dt_halves(name):
    errors = []
    for dt in (1e-3, 5e-4):
        setup = replace(SATURATED[name], dt=dt)
        kernel = simulate(setup).metrics.as_dict()
        reference = simulate_reference(setup)[1].as_dict()
        assert kernel["peak_torque"] == pytest.approx(setup.robot.torque_limit, rel=1e-12)
        errors.append(max(relative(kernel, reference, RMS_AND_ITAE).values()))
    assert errors[0] < 5e-3
    assert errors[1] < 0.7 * errors[0], errors
