"""The wheels' own inertia J_w and the gear friction c tanh(φ̇/ω_ε) + b φ̇ in the compiled loops.

Checked against: the loop as it was before they existed (the monolithic kernel, kept verbatim) with both at 0;
closed forms of a torque step from rest (v̇ = 2τ/(r (m + 2 J_w/r²)), friction holding the robot still, the
terminal speed under viscous friction); and the scipy twins of `tests.oracles`, which add the wheels from
energy and virtual work (`wheel_terms`) rather than from the kernel's formulas.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from tests import throwaway_controller
from tests.core import constant_command
from tests.core.cross_check import assert_rms_and_itae_agree
from tests.oracles import monolithic_kernel
from tests.oracles.motor_ode import simulate_motor_reference
from tests.oracles.reference_ode import simulate_reference
from tests.oracles.sampled_ode import simulate_sampled_reference
from tests.oracles.wheel_terms import accelerations as oracle_accelerations
from wmrlab.core import specialise
from wmrlab.core.control_rate import SampledControl
from wmrlab.core.gains import gains_for
from wmrlab.core.metrics import Metrics
from wmrlab.core.motor import Actuator
from wmrlab.core.robot import RobotParams, accelerations_closed_form, reduced_matrices
from wmrlab.core.sensors import Sensors
from wmrlab.core.setup import Disturbance, SimulationSetup
from wmrlab.core.simulate import kernel_parameters, simulate
from wmrlab.core.trajectories import Circle, Eight, Linear
from wmrlab.errors import SpecError

ZERO_WHEELS = {"wheel_inertia": 0.0, "wheel_friction": (0.0, 0.0)}
# the thesis's robot with heavy wheels and geared friction; a plant that differs from it in every wheel figure
WHEELED = RobotParams(wheel_inertia=0.6, wheel_friction=(1.5, 0.4), friction_smoothing=0.05)
WHEELED_PLANT = RobotParams(mass=130.0, inertia=16.0, com_offset=0.12, wheel_inertia=0.9,
                            wheel_friction=(2.5, 0.8))


@pytest.mark.parametrize("controller", ["bsc", "bsc_pid", "bsc_npid"])
@pytest.mark.parametrize("dynamics", ["appendix", "text"])
def test_wheels_at_zero_give_the_loop_as_it_was_before_them_bit_for_bit(controller, dynamics):
    plant = RobotParams(mass=130.0, inertia=17.0, com_offset=0.12, **ZERO_WHEELS, friction_smoothing=3.0)
    setup = SimulationSetup(controller, trajectory=Eight(), duration=3.0, initial_pose=(0.3, -0.2, 0.4),
                            dynamics=dynamics, robot=RobotParams(**ZERO_WHEELS), plant=plant,
                            disturbance=Disturbance(4.0, 2.0))
    series, metrics = monolithic_kernel.simulate_monolithic(setup)
    result = simulate(setup)
    assert result.series.tobytes() == series.tobytes()
    assert result.metrics.as_dict() == Metrics.from_vector(metrics).as_dict()


def test_realistic_loop_with_wheels_at_zero_ignores_the_smoothing_bit_for_bit():
    base = SimulationSetup("bsc_npid", trajectory=Eight(), duration=1.0,
                           control=SampledControl(200.0, delay=1),
                           sensors=Sensors(encoder_ticks=4096, pose_noise=(1e-3, 1e-3, 1e-3)),
                           actuator=Actuator("dc_motor"))
    explicit = replace(base, robot=RobotParams(**ZERO_WHEELS, friction_smoothing=7.0))
    assert simulate(base).series.tobytes() == simulate(explicit).series.tobytes()


@pytest.fixture(scope="module")
def constant():
    with throwaway_controller.registered(constant_command.CONTROLLER) as controller:
        yield controller.name


def _step(controller, plant, u1=0.0, u2=0.0, **fields):
    """A torque step from rest: the nominal model has no wheels, so τ_r = τ_l = r m_t u₁/2 (± the turn)."""
    gains = gains_for(controller, u1=u1, u2=u2)
    return simulate(SimulationSetup(controller, gains=gains, trajectory=Linear(), plant=plant, **fields))


@pytest.mark.parametrize("dynamics", ["appendix", "text"])
def test_straight_torque_step_from_rest_accelerates_at_the_closed_form(constant, dynamics):
    nominal, plant = RobotParams(), replace(RobotParams(), wheel_inertia=0.8)
    result = _step(constant, plant, u1=0.5, duration=2.0, dynamics=dynamics)
    tau = 0.5 * nominal.wheel_radius * nominal.mass * 0.5
    assert np.allclose(result["tau_r"], tau, rtol=1e-14) and np.allclose(result["tau_l"], tau, rtol=1e-14)
    r, m, J = plant.wheel_radius, plant.mass, plant.wheel_inertia
    a = 2.0 * tau / (r * (m + 2.0 * J / r**2))
    t = result["t"]
    np.testing.assert_allclose(result["v"], a * t, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(result["x"], 0.5 * a * t**2, rtol=1e-12, atol=1e-15)
    assert np.all(result["omega"] == 0.0)
    assert a < 2.0 * tau / (r * m) / 1.5  # the wheels take a third of the push here


def test_turning_torque_step_spins_up_at_the_closed_form(constant):
    nominal, plant = RobotParams(), replace(RobotParams(), wheel_inertia=0.8)
    result = _step(constant, plant, u2=0.3, duration=1.0)
    r, L, m, d = plant.wheel_radius, plant.half_track, plant.mass, plant.com_offset
    J, inertia = plant.wheel_inertia, plant.inertia
    difference = result["tau_r"] - result["tau_l"]  # τ_r − τ_l = r (I − m d²) u₂ / L of the nominal model
    np.testing.assert_allclose(difference, r * (nominal.inertia - m * d * d) * 0.3 / L, rtol=1e-13)
    alpha = L * difference[0] / (r * (inertia - m * d * d + 2.0 * J * L * L / r**2))
    np.testing.assert_allclose(result["omega"], alpha * result["t"], rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(result["v"], 0.0, atol=1e-15)


def test_coulomb_friction_above_the_torque_holds_the_robot_up_to_the_smoothing(constant):
    plant = replace(RobotParams(), wheel_inertia=0.8, wheel_friction=(5.0, 0.0))
    result = _step(constant, plant, u1=0.5, duration=3.0)
    tau = 0.5 * plant.wheel_radius * plant.mass * 0.5  # 4.05 N·m per wheel, below c = 5 N·m
    # at rest up to the smoothing: c tanh(φ̇/ω_ε) = τ at φ̇ = ω_ε atanh(τ/c)
    creep = plant.wheel_radius * plant.friction_smoothing * math.atanh(tau / 5.0)
    assert result["v"][-1] == pytest.approx(creep, rel=1e-9)
    free = _step(constant, replace(plant, wheel_friction=(0.0, 0.0)), u1=0.5, duration=3.0)
    # it creeps at that speed from the first instants on: 0.35 % of the distance it covers without friction
    assert 0.95 * creep * 3.0 < result["x"][-1] <= creep * 3.0 < 0.01 * free["x"][-1]


def test_coulomb_friction_below_the_torque_takes_its_share_of_the_push(constant):
    plant = replace(RobotParams(), wheel_inertia=0.8, wheel_friction=(3.0, 0.0))
    result = _step(constant, plant, u1=0.5, duration=2.0)
    tau, r = 0.5 * plant.wheel_radius * plant.mass * 0.5, plant.wheel_radius
    late = result["t"] > 1.0  # φ̇ far above ω_ε: tanh = 1 to double precision
    slope = np.polyfit(result["t"][late], result["v"][late], 1)[0]
    assert slope == pytest.approx(2.0 * (tau - 3.0) / (r * plant.effective_mass), rel=1e-9)


def test_viscous_friction_gives_the_terminal_speed_r_tau_over_b(constant):
    plant = replace(RobotParams(), wheel_inertia=0.2, wheel_friction=(0.0, 2.0))
    result = _step(constant, plant, u1=0.05, duration=20.0)
    tau, r = 0.5 * plant.wheel_radius * plant.mass * 0.05, plant.wheel_radius
    time_constant = plant.effective_mass * r * r / (2.0 * 2.0)
    t = result["t"]
    np.testing.assert_allclose(result["v"], r * tau / 2.0 * (1.0 - np.exp(-t / time_constant)), rtol=1e-9,
                               atol=1e-13)


def test_the_compiled_accelerations_equal_the_closed_form_and_the_twins_solve():
    module = specialise.kernel_for("bsc")
    rng = np.random.default_rng(7)
    for dynamics in ("appendix", "text"):
        setup = SimulationSetup("bsc", robot=WHEELED, plant=WHEELED_PLANT, dynamics=dynamics)
        P = kernel_parameters(setup)
        for v, omega, tau_r, tau_l in rng.normal(0.0, [1.0, 1.0, 20.0, 20.0], size=(20, 4)):
            compiled = module._accelerations(v, omega, tau_r, tau_l, P)
            closed = accelerations_closed_form(WHEELED_PLANT, v, omega, tau_r, tau_l, dynamics)
            matrices = reduced_matrices(WHEELED_PLANT, 0.3, v, omega, dynamics)
            solved = oracle_accelerations(WHEELED_PLANT, matrices, v, omega, np.array([tau_r, tau_l]))
            np.testing.assert_allclose(compiled, closed, rtol=1e-13, atol=1e-13)
            np.testing.assert_allclose(compiled, solved, rtol=1e-11, atol=1e-12)


CLOSED_LOOP = {
    "bsc-eight": SimulationSetup("bsc", trajectory=Eight(), duration=4.0, initial_pose=(0.3, -0.2, 0.4),
                                 robot=WHEELED, plant=WHEELED_PLANT),
    "npid-circle-text": SimulationSetup("bsc_npid", trajectory=Circle(), duration=4.0, dynamics="text",
                                        initial_pose=(0.5, 0.5, 1.0), robot=WHEELED, plant=WHEELED_PLANT,
                                        disturbance=Disturbance(4.0, 2.0)),
    "pid-linear-nominal": SimulationSetup("bsc_pid", trajectory=Linear(), duration=3.0,
                                          initial_pose=(0.2, 0.1, 0.2), robot=WHEELED),
}


@pytest.mark.parametrize("name", CLOSED_LOOP)
def test_closed_loop_with_wheels_agrees_with_the_scipy_twin(name):
    setup = CLOSED_LOOP[name]
    kernel = simulate(setup)
    series, reference = simulate_reference(setup)
    assert_rms_and_itae_agree(kernel, reference, setup.steps)
    np.testing.assert_allclose(kernel.series[:, 1:4], series[:, 1:4], rtol=0, atol=1e-5)  # x, y, θ
    # the torques once the thesis gains' start (tens of kN·m in the first milliseconds) has passed
    late, torques = kernel["t"] > 0.5, slice(16, 18)
    scale = np.abs(series[late, torques]).max()
    np.testing.assert_allclose(kernel.series[late, torques], series[late, torques], rtol=0, atol=1e-4 * scale)


def test_nominal_wheels_are_compensated_a_plant_without_them_is_not():
    """A controller that knows the plant's wheels tracks as well as one without wheels on a robot without
    them; one that does not know them tracks worse."""
    base = CLOSED_LOOP["bsc-eight"]
    matched = simulate(replace(base, plant=None)).metrics.rms_epose
    ignorant = simulate(replace(base, robot=RobotParams(), plant=WHEELED)).metrics.rms_epose
    bare = simulate(replace(base, robot=RobotParams(), plant=None)).metrics.rms_epose
    assert matched == pytest.approx(bare, rel=1e-6)  # an exact inverse: ẇ = u whatever the wheels
    assert ignorant > matched


def test_dc_motors_with_wheels_agree_with_the_dop853_twin():
    setup = SimulationSetup("bsc_pid", gains=gains_for("bsc_pid", kx=2.0, ky=4.0, kth=3.0, kp1=8.0, ki1=1.0,
                                                       kd1=0.5, kp2=8.0, ki2=1.0, kd2=0.5),
                            duration=2.0, trajectory=Linear(0.3, 0.4), initial_pose=(0.05, -0.05, 0.9),
                            actuator=Actuator("dc_motor"), robot=WHEELED, plant=WHEELED_PLANT)
    result = simulate(setup)
    twin = simulate_motor_reference(setup)
    assert not result.metrics.diverged
    path = np.column_stack([result["x"], result["y"], result["theta"]])
    np.testing.assert_allclose(path, twin["state"][:, :3], atol=1e-6)


def _sampled_gap(actuator: Actuator, dt: float) -> float:
    """The largest |x, y, θ| difference from the twin at the 50-Hz samples."""
    setup = SimulationSetup("bsc_npid", gains=gains_for("bsc_npid", kx=2.0, ky=4.0, kth=3.0, kp1=8.0, ki1=1.0,
                                                        kd1=0.5, kp2=8.0, ki2=1.0, kd2=0.5),
                            duration=1.5, dt=dt, initial_pose=(0.3, -0.2, 0.2), actuator=actuator,
                            control=SampledControl(50.0, delay=1), robot=WHEELED, plant=WHEELED_PLANT)
    result = simulate(setup)
    twin = simulate_sampled_reference(setup)
    at_samples = np.column_stack([result["x"], result["y"], result["theta"]])[::int(round(0.02 / dt))]
    return float(np.abs(at_samples - twin["state"][:, :3]).max())


def test_sampled_control_with_wheels_agrees_with_the_twin():
    """The DC motors' current rises smoothly and RK4 at 1 ms follows the twin to 2e-7. Ideal actuators step
    the wheel torque at each sample, and a wheel that reverses crosses the friction's tanh knee
    (±ω_ε = ±0.01 rad/s) within one step, which RK4 resolves only to low order: 7e-6 at 1 ms, shrinking
    with dt."""
    assert _sampled_gap(Actuator("dc_motor"), 1e-3) < 1e-6
    coarse, fine = _sampled_gap(Actuator(), 1e-3), _sampled_gap(Actuator(), 5e-4)
    assert coarse < 2e-5 and fine < coarse / 2.0


def test_a_step_too_coarse_for_the_friction_is_refused_naming_dt():
    plant = replace(RobotParams(), wheel_friction=(5.0, 0.0))
    rate = plant.friction_rate()
    SimulationSetup("bsc", plant=plant, dt=2.0 / rate)
    with pytest.raises(SpecError) as info:
        SimulationSetup("bsc", plant=plant, dt=3.0 / rate)
    assert info.value.field == "dt" and "friction_smoothing" in str(info.value)
    # the nominal model's friction is a feed-forward only: no step limit
    SimulationSetup("bsc", robot=plant, plant=RobotParams(), dt=3.0 / rate)
