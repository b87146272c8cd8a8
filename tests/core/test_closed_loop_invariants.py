"""Behaviour of the compiled closed loop that follows from the equations alone."""

import math
from dataclasses import replace

import numpy as np
import pytest

from wmrlab.core import SimulationSetup, simulate
from wmrlab.core.gains import gains_for
from wmrlab.core.kernel import wrap_angle
from tests.oracles.reference_ode import heading_error
from wmrlab.core.robot import RobotParams
from wmrlab.core.trajectories import Circle, Eight, Formula, Linear, reference_profile

EVERY_TRAJECTORY = [Linear(), Linear(-1.0, 0.2), Eight(), Eight(3.0, 4.0, 2.0, 3.0), Circle(),
                    Circle(1.0, -1.5), Formula("3*sin(t/4)", "t**2/10 + 2*t"),
                    Formula("sqrt(1+t)*cos(t/2)", "sqrt(1+t)*sin(t/2)")]
CONSTANT_VELOCITY = [Linear(), Linear(0.3, -2.0), Circle(), Circle(4.0, -0.3)]
RIGID = RobotParams(com_offset=0.0)


def _on_reference(controller: str, trajectory, dynamics: str = "appendix", duration: float = 8.0):
    x_r, y_r, theta_r, v_r, omega_r = reference_profile(trajectory, np.array([0.0]))[0, :5]
    return SimulationSetup(controller, trajectory=trajectory, duration=duration, robot=RIGID,
                           dynamics=dynamics, initial_pose=(x_r, y_r, theta_r),
                           initial_velocity=(v_r, omega_r))


def _max_errors(result) -> tuple[float, float]:
    """Largest pose error (e_x, e_y, e_θ) and largest velocity error (e_v, e_ω) over the run."""
    series = np.abs(result.series)
    return float(series[:, [11, 12, 13]].max()), float(series[:, [14, 15]].max())


def _assert_stays_on(setup):
    """Errors stay at RK4's truncation level, and shrink with dt⁴ (not a drift of the model).

    The exact closed loop stays on the reference; RK4 evaluates the controller at stage states that are
    O(dt²) off it, and the high gains turn that into ~1e-8 rad/s of e_ω at dt = 1 ms.
    """
    result = simulate(setup)
    assert not result.metrics.diverged
    pose, velocity = _max_errors(result)
    assert pose < 1e-9 and velocity < 1e-7
    assert result.metrics.rms_epose < 1e-10
    finer_pose, finer_velocity = _max_errors(simulate(replace(setup, dt=setup.dt / 2)))
    assert finer_velocity < max(velocity / 10, 1e-10)  # unless already at rounding level


@pytest.mark.parametrize("dynamics", ["appendix", "text"])
@pytest.mark.parametrize("trajectory", EVERY_TRAJECTORY, ids=repr)
def test_bsc_started_on_the_reference_stays_on_it(trajectory, dynamics):
    """e = 0 and w = w_r make u = ẇ_r (eqs. 4.36, 4.46, 4.49); the computed torque reproduces it exactly."""
    _assert_stays_on(_on_reference("bsc", trajectory, dynamics))


@pytest.mark.parametrize("controller", ["bsc", "bsc_pid", "bsc_npid"])
@pytest.mark.parametrize("trajectory", CONSTANT_VELOCITY, ids=repr)
def test_every_controller_stays_on_a_constant_velocity_reference(controller, trajectory):
    """With ẇ_r = 0 the PID and NPID loops see e = 0 and command u = 0: nothing moves the robot off."""
    _assert_stays_on(_on_reference(controller, trajectory))


def test_com_offset_breaks_the_invariant():
    """The invariant needs d = 0: with the thesis's d = 0.1 m the same start leaves the reference."""
    setup = _on_reference("bsc", Circle())
    result = simulate(replace(setup, robot=RobotParams()))
    assert result.metrics.rms_epose > 1e-4


class TestWrapAngle:
    def test_range_is_minus_pi_inclusive_to_pi_exclusive(self):
        for a in np.linspace(-20.0, 20.0, 4001):
            w = wrap_angle(a)
            assert -math.pi <= w < math.pi
            assert math.isclose(math.cos(w), math.cos(a), abs_tol=1e-12)
            assert math.isclose(math.sin(w), math.sin(a), abs_tol=1e-12)

    def test_boundaries(self):
        assert wrap_angle(math.pi) == -math.pi
        assert wrap_angle(-math.pi) == -math.pi
        assert wrap_angle(3 * math.pi) == pytest.approx(-math.pi)
        assert wrap_angle(math.pi - 1e-9) == pytest.approx(math.pi - 1e-9)
        assert wrap_angle(0.0) == 0.0

    def test_reference_implementation_agrees(self):
        for a in np.random.default_rng(0).uniform(-50, 50, 1000):
            assert wrap_angle(a) == pytest.approx(heading_error(a, 0.0), abs=1e-12)


def test_heading_error_across_plus_minus_pi_is_small():
    """θ_r just below π and θ just above −π differ by 0.002 rad, not by 2π − 0.002."""
    trajectory = Linear(-1.0, 1e-3)  # θ_r = π − 0.001
    theta_r = float(reference_profile(trajectory, np.array([0.0]))[0, 2])
    assert theta_r == pytest.approx(math.pi - 1e-3, abs=1e-9)
    result = simulate(SimulationSetup("bsc", trajectory=trajectory, duration=5.0,
                                      initial_pose=(0.0, 0.0, -math.pi + 1e-3)))
    assert result["e_theta"][0] == pytest.approx(-2e-3, abs=1e-9)
    # the robot keeps its heading (mod 2π) instead of turning around
    assert np.abs(np.angle(np.exp(1j * (result["theta"] - math.pi)))).max() < 0.01
    assert np.abs(result["e_theta"]).max() < 0.01


def test_whole_turns_in_the_initial_heading_change_nothing():
    base = SimulationSetup("bsc_npid", trajectory=Eight(), duration=10.0, initial_pose=(1.0, 2.0, 0.5))
    turned = simulate(replace(base, initial_pose=(1.0, 2.0, 0.5 + 6 * math.pi)))
    plain = simulate(base)
    np.testing.assert_allclose(turned["e_theta"], plain["e_theta"], atol=1e-9)
    np.testing.assert_allclose(turned["theta"] - 6 * math.pi, plain["theta"], atol=1e-9)


def test_circling_reference_crosses_pi_without_a_jump_in_the_error():
    """θ_r passes ±π every lap of the circle; e_θ stays small and continuous through it."""
    result = simulate(SimulationSetup("bsc", trajectory=Circle(2.0, 1.0), duration=15.0))
    theta_r = result["theta_r"]
    assert theta_r.max() > 3 * math.pi  # several crossings of an odd multiple of π
    settled = result["t"] > 3.0
    assert np.abs(result["e_theta"][settled]).max() < 0.05
    assert np.abs(np.diff(result["e_theta"])).max() < 0.05


class TestDivergence:
    @pytest.mark.parametrize("setup", [
        SimulationSetup("bsc_npid", dt=0.05, duration=10.0),  # N·dt = 5: RK4 is unstable on the filter
        SimulationSetup("bsc", gains=gains_for("bsc", k1=1e5, k2=1e5), duration=5.0),
        SimulationSetup("bsc_pid", trajectory=Eight(), gains=gains_for("bsc_pid", kd1=1e3), duration=5.0),
    ], ids=["dt-too-large", "huge-bsc-gains", "huge-derivative-gain"])
    def test_blow_up_stops_early_with_finite_metrics(self, setup):
        result = simulate(setup)
        m = result.metrics
        assert m.diverged is True
        assert 0.0 <= m.diverged_at < setup.duration
        assert m.samples == len(result.series) < setup.steps + 1
        assert m.diverged_at == pytest.approx(m.samples * setup.dt)
        assert np.isfinite(result.series).all()
        values = [v for k, v in m.as_dict().items() if isinstance(v, float)]
        assert all(math.isfinite(v) for v in values)

    def test_far_start_is_not_taken_for_a_blow_up(self):
        """The bound counts from the initial position error: 2 km off is a start, not a divergence."""
        m = simulate(SimulationSetup("bsc_npid", duration=2.0, initial_pose=(2000.0, 0.0, 0.0))).metrics
        assert not m.diverged and m.samples == 2001

    def test_converging_run_is_not_diverged(self):
        m = simulate(SimulationSetup("bsc_npid", duration=2.0)).metrics
        assert m.diverged is False and m.diverged_at is None and m.samples == 2001
