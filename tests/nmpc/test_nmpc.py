"""NMPC against the finite-horizon LQR of its linearisation (small errors, no limits), and within its
limits."""

from __future__ import annotations

import numpy as np
import pytest

from wmrlab.core import Linear, RobotParams, SimulationSetup, controllers, simulate
from wmrlab.core.control_rate import SampledControl
from wmrlab.core.motor import IDEAL, Actuator
from wmrlab.core.nmpc.settings import NmpcSettings
from wmrlab.core.nmpc.solver import NmpcSolver
from wmrlab.core.robot import accelerations_closed_form
from wmrlab.errors import SpecError

ROBOT = RobotParams()
SETTINGS = NmpcSettings(horizon=0.6, steps=12, w_pose=100.0, w_heading=10.0, w_velocity=1.0, w_torque=1.0)


def rk4(state, torque, h, substeps=2):
    """The thesis's appendix model (`accelerations_closed_form`), RK4 in `substeps` steps, in numpy."""
    def rates(s):
        x, y, th, v, w = s
        dv, dw = accelerations_closed_form(ROBOT, v, w, *torque)
        d = ROBOT.com_offset
        return np.array([v * np.cos(th) - d * w * np.sin(th), v * np.sin(th) + d * w * np.cos(th), w, dv, dw])
    s, step = np.array(state, dtype=float), h / substeps
    for _ in range(substeps):
        k1 = rates(s)
        k2 = rates(s + 0.5 * step * k1)
        k3 = rates(s + 0.5 * step * k2)
        k4 = rates(s + step * k3)
        s = s + step / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return s


def lqr_first_gain(settings: NmpcSettings, scale: float = 100.0) -> np.ndarray:
    """K_0 of the finite-horizon discrete LQR on the model linearised along x_r = t (v_r = 1, θ_r = 0)."""
    h, eps = settings.interval, 1e-6
    base = np.array([0.0, 0.0, 0.0, 1.0, 0.0])
    A = np.column_stack([(rk4(base + eps * e, (0, 0), h) - rk4(base - eps * e, (0, 0), h)) / (2 * eps)
                         for e in np.eye(5)])
    B = np.column_stack([(rk4(base, eps * e, h) - rk4(base, -eps * e, h)) / (2 * eps) for e in np.eye(2)])
    Q = h * np.diag([settings.w_pose] * 2 + [settings.w_heading] + [settings.w_velocity] * 2)
    R = h * settings.w_torque / scale**2 * np.eye(2)
    P = Q
    for _ in range(settings.steps):
        K = np.linalg.solve(R + B.T @ P @ B, B.T @ P @ A)
        P = Q + A.T @ P @ (A - B @ K)
    return K


def test_small_errors_without_limits_give_the_lqr_torques():
    solver = NmpcSolver(ROBOT, IDEAL, "appendix", SETTINGS, Linear(1.0, 0.0))
    K = lqr_first_gain(SETTINGS)
    rng = np.random.default_rng(5)
    for _ in range(3):  # the nonlinear terms part them by ~(error size) relative: 1e-4 here
        error = 1e-4 * rng.normal(size=5)
        solver.reset()
        torque = np.array(solver.step(0.0, tuple(np.array([0, 0, 0, 1.0, 0]) + error), 0.0))
        assert np.abs(torque + K @ error).max() <= 1e-3 * np.abs(K @ error).max()


def test_it_tracks_a_small_offset_to_zero_without_limits():
    setup = SimulationSetup("nmpc", trajectory=Linear(1.0, 0.0), duration=3.0, initial_pose=(0.0, 0.05, 0.0),
                            initial_velocity=(1.0, 0.0), control=SampledControl(50.0))
    run = simulate(setup)
    assert run.metrics.final_epose < 1e-3 and not run.metrics.diverged
    assert run.notes and "outside the compiled loop" in run.notes[0]


def test_it_never_asks_the_drive_for_more_voltage_than_it_has():
    """With DC motors the drive clips its voltage whenever a command needs more: NMPC's never does, while
    it runs at the current limit or the voltage limit a good part of the chase."""
    setup = SimulationSetup("nmpc", duration=2.0, robot=RobotParams(torque_limit=20.45),
                            actuator=Actuator(type="dc_motor"), control=SampledControl(50.0))
    run = simulate(setup)
    motor = setup.actuator
    rows = np.arange(0, len(run.series), setup.control.steps_per_sample(setup.dt))
    speed_r = (run["v"][rows] + ROBOT.half_track * run["omega"][rows]) / ROBOT.wheel_radius
    volts = motor.resistance * run["tau_c_r"][rows] / (motor.gear_ratio * motor.torque_constant) \
        + motor.back_emf_constant * motor.gear_ratio * speed_r
    assert np.abs(volts).max() <= motor.voltage_limit * (1 + 1e-6)
    assert np.mean(np.abs(volts) > 0.99 * motor.voltage_limit) > 0.3
    assert run.metrics.as_dict().get("voltage_limit_time", 0.0) == 0.0


def test_settings_are_its_gains_and_bad_ones_name_the_field():
    gains = controllers.get("nmpc").default_gains()
    assert (gains.horizon, gains.steps) == (0.6, 15.0)
    with pytest.raises(SpecError, match="gains.steps"):
        NmpcSettings(steps=0)
    with pytest.raises(SpecError, match="gains.w_torque"):
        NmpcSettings(w_torque=-1.0)


def test_it_plans_with_the_limit_the_actuators_apply():
    """The plant's torque limit (the one the loop clips at), and the DC motors' current limit below it."""
    from dataclasses import replace

    from wmrlab.core.controllers.nmpc import NmpcLaw

    setup = SimulationSetup("nmpc", plant=RobotParams(torque_limit=20.45), control=SampledControl(50.0))
    assert NmpcLaw(setup).solver.limit == 20.45
    motors = replace(setup, plant=RobotParams(torque_limit=40.0), actuator=Actuator(type="dc_motor"))
    assert NmpcLaw(motors).solver.limit == pytest.approx(20.45)


def test_without_a_control_rate_it_replans_every_20_ms_and_holds_between():
    from wmrlab.core.controllers.nmpc import recording_laws

    setup = SimulationSetup("nmpc", duration=0.5)  # no torque limit: no two plans both sit on it
    with recording_laws() as laws:
        run = simulate(setup)
    assert len(laws[-1].solver.solve_times) == 26  # t = 0, 0.02, …, 0.5
    held = run["tau_r"][:20]
    assert np.all(held == held[0]) and run["tau_r"][20] != held[0]
