"""The literature baselines written a second time, for the DOP853 cross-check of `reference_ode`.

Each function returns a baseline's commanded accelerations u = (v̇, ω̇) and kinematic command w_c = (v_c, ω_c)
at one state, written from the sources' equations independently of the compiled laws in
`wmrlab.core.controllers`: the reference and its derivatives come from the trajectory itself (not from the
kernel's reference row), matrices and `np.linalg.solve` replace the worked-out inverses, and the time-varying
gains of the linear law are differentiated by central differences instead of in closed form.
`BaselineClosedLoop` plugs them into `reference_ode.ClosedLoop`, which keeps the plant and the computed torque.
"""

from __future__ import annotations

import math

import numpy as np

from wmrlab.core.controllers.sliding_mode import D_MIN
from tests.oracles.reference_ode import ClosedLoop, heading_error, reference_at, simulate_reference
from wmrlab.core.robot import configuration_matrices
from wmrlab.errors import SpecError

# Time step of the central differences of the linear law's gains [s]: truncation ~h², rounding ~1e-16/h.
_GAIN_RATE_STEP = 1e-5


def pose_error(s: np.ndarray, reference: tuple[float, ...]) -> np.ndarray:
    """(e_x, e_y, e_θ) of eq. 4.24: the world-frame error rotated into the robot frame."""
    x, y, theta = s[:3]
    rotation = np.array([[math.cos(theta), math.sin(theta)], [-math.sin(theta), math.cos(theta)]])
    e_xy = rotation @ np.array([reference[0] - x, reference[1] - y])
    return np.array([e_xy[0], e_xy[1], heading_error(reference[2], theta)])


def error_rate(e: np.ndarray, v: float, omega: float, reference: tuple[float, ...], d: float) -> np.ndarray:
    """ė of eq. 4.32 with the centre-of-mass offset d."""
    v_r, omega_r = reference[3], reference[4]
    return np.array([omega * e[1] - v + v_r * math.cos(e[2]),
                     -omega * (d + e[0]) + v_r * math.sin(e[2]),
                     omega_r - omega])


def feedback_linearization(loop: ClosedLoop, t: float, s: np.ndarray, reference) -> tuple[np.ndarray, np.ndarray]:
    """p̈ = T ẇ + Ṫ w (eq. 3.34 differentiated) solved for ẇ so that p̈ = p̈_r + K_d ė_p + K_p e_p."""
    g = loop.gains
    theta, v, omega = s[2], s[3], s[4]
    _, _, _, S, S_dot = configuration_matrices(loop.nominal, theta, omega)
    T, T_dot = S[:2], S_dot[:2]  # the rows of (ẋ, ẏ)
    w = np.array([v, omega])
    p_r, dp_r, ddp_r, _ = loop.setup.trajectory.derivatives(np.array([t]))[:, :, 0]
    a = ddp_r + np.array([g.kdx, g.kdy]) * (dp_r - T @ w) + np.array([g.kpx, g.kpy]) * (p_r - s[:2])
    return np.linalg.solve(T, a - T_dot @ w), np.linalg.solve(T, dp_r)


def _linear_command(loop: ClosedLoop, t: float, e: np.ndarray) -> np.ndarray:
    """w_c = (v_r cos e_θ, ω_r) + K(t) e with k1 = k3 = 2ζ√(ω_r² + b v_r²), k2 = b v_r (De Luca et al. 2001)."""
    g = loop.gains
    v_r, omega_r = reference_at(loop.setup.trajectory, t)[3:5]
    k13 = 2.0 * g.zeta * math.sqrt(max(omega_r**2 + g.b * v_r**2, 0.0))
    gain = np.array([[k13, 0.0, 0.0], [0.0, g.b * v_r, k13]])
    return np.array([v_r * math.cos(e[2]), omega_r]) + gain @ e


def linear_feedback(loop: ClosedLoop, t: float, s: np.ndarray, reference) -> tuple[np.ndarray, np.ndarray]:
    """u = ẇ_c + K (w_c − w) (eq. 4.46), ẇ_c = ∂w_c/∂t (central differences) + ∂w_c/∂e · ė (eq. 4.32)."""
    g = loop.gains
    v, omega = s[3], s[4]
    e = pose_error(s, reference)
    w_c = _linear_command(loop, t, e)
    h = _GAIN_RATE_STEP
    time_rate = (_linear_command(loop, t + h, e) - _linear_command(loop, t - h, e)) / (2.0 * h)
    v_r, omega_r = reference[3], reference[4]
    k13 = 2.0 * g.zeta * math.sqrt(max(omega_r**2 + g.b * v_r**2, 0.0))
    jacobian = np.array([[k13, 0.0, -v_r * math.sin(e[2])], [0.0, g.b * v_r, k13]])
    w_c_dot = time_rate + jacobian @ error_rate(e, v, omega, reference, loop.nominal.com_offset)
    return w_c_dot + np.array([g.kv, g.kw]) * (w_c - np.array([v, omega])), w_c


def _boundary_layer(z: float, phi: float) -> float:
    return float(np.clip(z / phi, -1.0, 1.0))


def sliding_mode(loop: ClosedLoop, t: float, s: np.ndarray, reference) -> tuple[np.ndarray, np.ndarray]:
    """Yang & Kim 1999: the reaching law ṡ = −Q s − P sat(s) on s1 = ė_x + k1 e_x, s2 = ė_y + k2 e_y + k0 sat(e_y) e_θ.

    ṡ1 = −v̇ + r1 is solved for v̇; ṡ2 = D θ̇_e + r2 for θ̇_e = ω_r − ω_c, with ė of the ω_c law at ω = ω_r
    and ω̇ ≈ ω̇_r there, D = v_r cos e_θ + k0 sat(e_y) held at D_MIN or above; ω is servoed with
    u_ω = ω̇_r + K_ω (ω_c − ω), which is also the ω̇ in r1.
    """
    g = loop.gains
    v, omega = s[3], s[4]
    v_r, omega_r, v_r_dot, omega_r_dot = reference[3:7]
    d = loop.nominal.com_offset
    e = pose_error(s, reference)
    sigma = _boundary_layer(e[1], g.phi)
    # lateral surface and its reaching law, at ω = ω_r
    e_dot_r = error_rate(e, v, omega_r, reference, d)
    s2 = e_dot_r[1] + g.k2 * e[1] + g.k0 * sigma * e[2]
    # ṡ2 = ë_y + k2 ė_y + k0 sat(e_y) θ̇_e, ë_y = −ω̇ (d + e_x) − ω ė_x + v̇_r sin e_θ + v_r cos e_θ θ̇_e
    r2 = -omega_r_dot * (d + e[0]) - omega_r * e_dot_r[0] + v_r_dot * math.sin(e[2]) + g.k2 * e_dot_r[1]
    coefficient = max(v_r * math.cos(e[2]) + g.k0 * sigma, D_MIN)
    heading_rate = (-g.q2 * s2 - g.p2 * _boundary_layer(s2, g.phi) - r2) / coefficient
    omega_c = omega_r - heading_rate
    omega_dot = omega_r_dot + g.kw * (omega_c - omega)
    # longitudinal surface at the measured ω; ṡ1 = ë_x + k1 ė_x,
    # ë_x = ω̇ e_y + ω ė_y − v̇ + v̇_r cos e_θ − v_r sin e_θ θ̇_e
    e_dot = error_rate(e, v, omega, reference, d)
    s1 = e_dot[0] + g.k1 * e[0]
    r1 = (omega_dot * e[1] + omega * e_dot[1] + v_r_dot * math.cos(e[2]) - v_r * math.sin(e[2]) * e_dot[2]
          + g.k1 * e_dot[0])
    v_dot = r1 + g.q1 * s1 + g.p1 * _boundary_layer(s1, g.phi)
    return np.array([v_dot, omega_dot]), np.array([v + s1, omega_c])


COMMANDS = {"feedback_linearization": feedback_linearization, "linear_feedback": linear_feedback,
            "sliding_mode": sliding_mode}


class BaselineClosedLoop(ClosedLoop):
    """`ClosedLoop` with a baseline's command in place of the thesis controllers'."""

    def law_for(self, controller: str):
        try:
            return COMMANDS[controller]
        except KeyError:
            raise SpecError("controller", controller,
                            f"the baselines' twin implements only {', '.join(COMMANDS)}") from None

    def control(self, t: float, s: np.ndarray, matrices: tuple | None = None) -> dict:
        reference = reference_at(self.setup.trajectory, t)
        u, w_c = self.velocity_law(self, t, s, reference)
        e_c = w_c - s[3:5]
        return {"reference": reference[:3], "w_c": w_c, "e_p": tuple(pose_error(s, reference)), "e_c": e_c,
                "tau": self.computed_torque(u, s, matrices), "controller_rates": np.zeros(4)}


def simulate_baseline_reference(setup, **options):
    """`reference_ode.simulate_reference` with a baseline's closed loop."""
    return simulate_reference(setup, loop=BaselineClosedLoop(setup), **options)
