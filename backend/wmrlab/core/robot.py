"""Robot parameters (Table 3.1) and the reduced dynamic model of the two-wheeled robot.

The `appendix` variant is Appendix A1 exactly: H̄ = SᵀHS, C̄ = SᵀCS + SᵀHṠ, Ē = SᵀE from the 3×3
matrices of eqs. 3.62–3.67. Worked out, C̄ = 0 and H̄ = diag(m_t, I − m_t d²). The `text` variant is
eq. 3.88 as printed: H̄ = diag(m_t, I) with the Coriolis terms m_t d ω² and m_t d ω v.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

DYNAMICS_VARIANTS = ("appendix", "text")


@dataclass(frozen=True)
class RobotParams:
    """Physical parameters of the robot (Table 3.1). SI units."""

    mass: float = 120.0  # m_t [kg]
    inertia: float = 15.0656  # I [kg·m²]
    wheel_radius: float = 0.135  # r [m]
    half_track: float = 0.33  # L, wheel to centre [m]
    com_offset: float = 0.10  # d, centre of mass ahead of the wheel axis [m]
    torque_limit: float | None = None  # τ_max [N·m]; None = no saturation (the thesis never applies it)

    def as_dict(self) -> dict:
        return asdict(self)


def configuration_matrices(p: RobotParams, theta: float, omega: float):
    """H, C, E, S, Ṡ of eqs. 3.62–3.67 as coded in Appendix A1."""
    m, d, r, L, I = p.mass, p.com_offset, p.wheel_radius, p.half_track, p.inertia
    s, c = np.sin(theta), np.cos(theta)
    H = np.array([[m, 0.0, m * d * s], [0.0, m, -m * d * c], [m * d * s, -m * d * c, I]])
    C = np.array([[0.0, 0.0, m * d * omega * c], [0.0, 0.0, m * d * omega * s], [0.0, 0.0, 0.0]])
    S = np.array([[c, -d * s], [s, d * c], [0.0, 1.0]])
    E = np.array([[c / r, c / r], [s / r, s / r], [L / r, -L / r]])
    S_dot = np.array([[-omega * s, -d * omega * c], [omega * c, -d * omega * s], [0.0, 0.0]])
    return H, C, E, S, S_dot


def reduced_matrices(p: RobotParams, theta: float, v: float, omega: float, variant: str = "appendix"):
    """(H̄, C̄, Ē) of the reduced model H̄ ẇ + C̄ w = Ē τ.

    `appendix`: computed from the configuration matrices (Appendix A1).
    `text`: eq. 3.88, H̄ = diag(m_t, I), C̄ w = (−m_t d ω², m_t d ω v).
    """
    if variant == "appendix":
        H, C, E, S, S_dot = configuration_matrices(p, theta, omega)
        return S.T @ H @ S, S.T @ C @ S + S.T @ H @ S_dot, S.T @ E
    if variant == "text":
        m, d, r, L = p.mass, p.com_offset, p.wheel_radius, p.half_track
        H_bar = np.diag([m, p.inertia])
        C_bar = np.array([[0.0, -m * d * omega], [m * d * omega, 0.0]])
        E_bar = np.array([[1 / r, 1 / r], [L / r, -L / r]])
        return H_bar, C_bar, E_bar
    raise ValueError(f"dynamics: got {variant!r}; allowed: {', '.join(DYNAMICS_VARIANTS)}")


def accelerations_closed_form(p: RobotParams, v: float, omega: float, tau_r: float, tau_l: float,
                              variant: str = "appendix") -> tuple[float, float]:
    """(v̇, ω̇) in closed form; what the compiled kernel integrates."""
    m, d, r, L, I = p.mass, p.com_offset, p.wheel_radius, p.half_track, p.inertia
    if variant == "appendix":
        return (tau_r + tau_l) / (r * m), L * (tau_r - tau_l) / (r * (I - m * d * d))
    # eq. 3.88: m v̇ − m d ω² = (τ_r + τ_l)/r,  I ω̇ + m d ω v = L (τ_r − τ_l)/r
    return ((tau_r + tau_l) / r + m * d * omega * omega) / m, (L * (tau_r - tau_l) / r - m * d * omega * v) / I
