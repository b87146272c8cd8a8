"""The physical bound against closed forms, the convex problem it solves, and runs that never beat it."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from scipy.optimize import minimize

from wmrlab.core import Formula, Linear, RobotParams, SimulationSetup, controllers, simulate, simulate_batch
from wmrlab.core.control_rate import SampledControl
from wmrlab.core.motor import Actuator
from wmrlab.core.physical_bound import epose_floor, physical_bound
from wmrlab.scenario import ScenarioSpec

THESIS = RobotParams(torque_limit=20.45)
A = 2 * 20.45 / (0.135 * 120.0)  # m/s², 2 τ_max/(r m_t); d · B = 0.1 · 2 L τ/(r (I − m d²)) is smaller
SPEED = math.sqrt(5.0)  # eq. 5.1's linear reference, v_x = 1, v_y = 2


def setup(**kw) -> SimulationSetup:
    return SimulationSetup(**{"controller": "bsc", "robot": THESIS, "duration": 10.0, **kw})


def test_thesis_case_is_0305_m_and_the_chase_closed_form():
    """From rest behind a reference at speed V: floor V t − A t²/2 until t = 2V/A, ∫ = (4/15) V⁵/A³."""
    spec = {"controller": "bsc", "duration": 10.0, "robot": "thesis", "trajectory": {"type": "linear"},
            "actuator": {"type": "dc_motor"}, "control": {"rate": 50.0}}
    bound = physical_bound(ScenarioSpec.parse(spec).to_setup())
    closed = math.sqrt(4 / 15 * SPEED**5 / A**3 / 10.0)
    assert bound.rms_epose == pytest.approx(0.305, rel=0.01)
    assert bound.rms_epose == pytest.approx(closed, rel=2e-3)  # the sample mean against the integral
    assert bound.acceleration_limit == pytest.approx(A)
    assert bound.catch_up_time == pytest.approx(2 * SPEED / A, abs=1e-3)
    assert bound.describe(0.4766) == "bound ≥ 0.304 m; this run is 1.57× the bound"


def test_a_step_in_position_has_the_minimum_time_floor():
    """A reference point D away at rest: floor D − A t²/2 until t₀ = √(2D/A), ∫ = (8/15) D² t₀."""
    distance = 3.0
    bound = physical_bound(setup(trajectory=Formula(x=str(distance), y="0")))
    t0 = math.sqrt(2 * distance / A)
    assert bound.rms_epose == pytest.approx(math.sqrt(8 / 15 * distance**2 * t0 / 10.0), rel=2e-3)
    assert bound.catch_up_time == pytest.approx(t0, abs=1e-3)


def test_references_the_robot_can_follow_give_0():
    gentle = physical_bound(setup(trajectory=Formula(x=f"{0.4 * A!r} * t**2", y="0")))
    moving = physical_bound(setup(initial_velocity=(SPEED, 0.0), initial_pose=(0.0, 0.0, math.atan2(2, 1))))
    assert gentle.rms_epose == 0.0 and moving.rms_epose == 0.0 and gentle.ratio(0.1) is None


def test_tightens_as_the_limit_falls_and_vanishes_as_it_grows():
    values = [physical_bound(setup(robot=replace(THESIS, torque_limit=tau))).rms_epose
              for tau in (5.0, 10.0, 20.45, 40.0, 400.0, 4000.0)]
    assert all(a > b for a, b in zip(values, values[1:]))
    assert values[-1] < 1e-3 * values[2]


def test_the_floor_is_the_optimum_of_the_convex_problem():
    """Minimise Σ (|p_r − p₀| − s_k)₊² over piecewise-constant |s̈| ≤ A on a coarse grid, numerically."""
    n, dt = 40, 0.1
    t = np.arange(n + 1) * dt
    target = SPEED * t
    lower = np.tril(np.array([[(k - j - 0.5) * dt * dt if j < k else 0.0 for j in range(n)]
                              for k in range(n + 1)]))

    def shortfall(a):
        gap = np.maximum(target - lower @ a, 0.0)
        return gap @ gap, -2.0 * lower.T @ gap

    best = minimize(shortfall, np.zeros(n), jac=True, bounds=[(-A, A)] * n, method="L-BFGS-B")
    floor = epose_floor(setup(duration=n * dt, dt=dt / 10))[::10]
    assert best.fun == pytest.approx(floor @ floor, rel=1e-3)


def test_does_not_apply_without_a_limit_or_with_the_text_dynamics():
    free = physical_bound(setup(robot=RobotParams()))
    text = physical_bound(setup(dynamics="text"))
    assert not free.applies and "torque_limit" in free.reason
    assert free.describe().startswith("no physical bound")
    assert not text.applies and "text dynamics" in text.reason


def test_no_run_goes_below_it():
    """Thesis gains and 24 random gain sets of two controllers, continuous and at 50 Hz with DC motors."""
    rng = np.random.default_rng(3)
    cases = [setup(duration=4.0),
             setup(duration=4.0, initial_pose=(2.0, -1.0, 1.0), trajectory=Linear(2.0, -1.0)),
             setup(duration=4.0, control=SampledControl(rate=50.0), actuator=Actuator(type="dc_motor"))]
    for case in cases:
        floor = epose_floor(case)
        run = simulate(case)
        assert np.all(run.e_pose >= floor[: len(run.e_pose)] - 1e-9)
        bound = physical_bound(case).rms_epose
        assert run.metrics.rms_epose >= bound > 0.05
        for controller in ("bsc", "bsc_npid"):
            rows = rng.uniform(0.0, 40.0, size=(12, controllers.get(controller).gain_width))
            batch = simulate_batch(replace(case, controller=controller, gains=None), rows)
            finished = ~np.asarray(batch["diverged"], dtype=bool)
            assert finished.sum() >= 6 and np.all(np.asarray(batch["rms_epose"])[finished] >= bound)
