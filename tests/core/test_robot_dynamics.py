"""The reduced dynamics: Appendix A1's matrices against the closed form, the `text` variant vs eq. 3.88."""

import numpy as np
import pytest

from wmrlab.core.robot import RobotParams, accelerations_closed_form, configuration_matrices, reduced_matrices

ROBOTS = [RobotParams(),
          RobotParams(mass=80.0, inertia=9.0, wheel_radius=0.2, half_track=0.25, com_offset=-0.15),
          RobotParams(com_offset=0.0)]


def _random_states(seed: int, n: int = 25):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        theta = rng.uniform(-4 * np.pi, 4 * np.pi)
        v, omega = rng.normal(0, 2, size=2)
        tau_r, tau_l = rng.normal(0, 50, size=2)
        yield theta, v, omega, tau_r, tau_l


@pytest.mark.parametrize("robot", ROBOTS)
def test_appendix_matrices_solved_equal_the_closed_form(robot):
    for theta, v, omega, tau_r, tau_l in _random_states(1):
        H, C, E = reduced_matrices(robot, theta, v, omega, "appendix")
        w_dot = np.linalg.solve(H, E @ [tau_r, tau_l] - C @ [v, omega])
        closed = accelerations_closed_form(robot, v, omega, tau_r, tau_l, "appendix")
        np.testing.assert_allclose(w_dot, closed, rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("robot", ROBOTS)
def test_appendix_reduction_is_sth_s_as_in_the_matlab_code(robot):
    """H̄ = SᵀHS, C̄ = SᵀCS + SᵀHṠ, Ē = SᵀE; worked out C̄ = 0 and H̄ = diag(m, I − m d²)."""
    m, I, d, r, L = robot.mass, robot.inertia, robot.com_offset, robot.wheel_radius, robot.half_track  # noqa: E741
    for theta, v, omega, _, _ in _random_states(2):
        H, C, E, S, S_dot = configuration_matrices(robot, theta, omega)
        # Ṡ really is dS/dt along θ̇ = ω (central difference in θ)
        h = 1e-6
        S_plus = configuration_matrices(robot, theta + h, omega)[3]
        S_minus = configuration_matrices(robot, theta - h, omega)[3]
        np.testing.assert_allclose(S_dot, omega * (S_plus - S_minus) / (2 * h), atol=1e-8)
        H_bar, C_bar, E_bar = reduced_matrices(robot, theta, v, omega, "appendix")
        np.testing.assert_allclose(H_bar, np.diag([m, I - m * d * d]), atol=1e-9)
        np.testing.assert_allclose(C_bar, np.zeros((2, 2)), atol=1e-9)
        np.testing.assert_allclose(E_bar, np.array([[1, 1], [L, -L]]) / r, atol=1e-12)


@pytest.mark.parametrize("robot", ROBOTS)
def test_text_variant_satisfies_eq_3_88(robot):
    """eq. 3.88: [m 0; 0 I] ẇ + [0 −m d θ̇; m d θ̇ 0] w = (1/r) [1 1; L −L] τ, with θ̇ = ω."""
    m, I, d, r, L = robot.mass, robot.inertia, robot.com_offset, robot.wheel_radius, robot.half_track  # noqa: E741
    for theta, v, omega, tau_r, tau_l in _random_states(3):
        v_dot, omega_dot = accelerations_closed_form(robot, v, omega, tau_r, tau_l, "text")
        # the two rows of eq. 3.88 written out
        assert m * v_dot - m * d * omega * omega == pytest.approx((tau_r + tau_l) / r, rel=1e-12, abs=1e-9)
        assert I * omega_dot + m * d * omega * v == pytest.approx(L * (tau_r - tau_l) / r, rel=1e-12,
                                                                  abs=1e-9)
        H, C, E = reduced_matrices(robot, theta, v, omega, "text")
        solved = np.linalg.solve(H, E @ [tau_r, tau_l] - C @ [v, omega])
        np.testing.assert_allclose(solved, [v_dot, omega_dot], rtol=1e-12, atol=1e-12)


def test_variants_differ_only_through_the_com_offset():
    """With d = 0 both variants reduce to m v̇ = (τ_r + τ_l)/r, I ω̇ = L (τ_r − τ_l)/r."""
    robot = RobotParams(com_offset=0.0)
    for _, v, omega, tau_r, tau_l in _random_states(4):
        a = accelerations_closed_form(robot, v, omega, tau_r, tau_l, "appendix")
        b = accelerations_closed_form(robot, v, omega, tau_r, tau_l, "text")
        np.testing.assert_allclose(a, b, rtol=1e-13)
    assert accelerations_closed_form(RobotParams(), 1.0, 1.0, 0.0, 0.0, "text") != (0.0, 0.0)


def test_unknown_variant_is_rejected():
    with pytest.raises(ValueError, match="dynamics"):
        reduced_matrices(RobotParams(), 0.0, 0.0, 0.0, "simulink")
