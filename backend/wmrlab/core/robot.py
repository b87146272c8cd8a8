"""Robot parameters (Table 3.1) and the reduced dynamic model of the two-wheeled robot.

The `appendix` variant is Appendix A1 exactly: H̄ = SᵀHS, C̄ = SᵀCS + SᵀHṠ, Ē = SᵀE from the 3×3
matrices of eqs. 3.62–3.67. Worked out, C̄ = 0 and H̄ = diag(m_t, I − m_t d²). The `text` variant is
eq. 3.88 as printed: H̄ = diag(m_t, I) with the Coriolis terms m_t d ω² and m_t d ω v.

The wheels' own inertia J_w (wheel plus rotor reflected through the gear) and the gear friction per wheel,
τ_f(φ̇) = c tanh(φ̇/ω_ε) + b φ̇, are added to either variant: H̄ gains diag(2 J_w/r², 2 J_w L²/r²) and each
wheel torque τ_j becomes τ_j − τ_f(φ̇_j), φ̇_{r,l} = (v ± L ω)/r. Both are 0 by default (the thesis's robot).
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import math

import numpy as np

from wmrlab.errors import SpecError

DYNAMICS_VARIANTS = ("appendix", "text")
DEFAULT_FRICTION_SMOOTHING = 0.01  # ω_ε [rad/s]
# RK4 stays stable on the gear friction's steepest decay (near rest, slope c/ω_ε + b) while dt · rate stays below
MAX_FRICTION_STEP = 2.5


@dataclass(frozen=True)
class RobotParams:
    """Physical parameters of the robot (Table 3.1). SI units."""

    mass: float = 120.0  # m_t [kg]
    inertia: float = 15.0656  # I [kg·m²]
    wheel_radius: float = 0.135  # r [m]
    half_track: float = 0.33  # L, wheel to centre [m]
    com_offset: float = 0.10  # d, centre of mass ahead of the wheel axis [m]
    torque_limit: float | None = None  # τ_max [N·m]; None = no saturation (the thesis never applies it)
    wheel_inertia: float = 0.0  # J_w about each axle, J_wheel + N_g² J_rotor [kg·m²]
    wheel_friction: tuple[float, float] = (0.0, 0.0)  # per gear: Coulomb c [N·m], viscous b [N·m·s/rad]
    friction_smoothing: float = DEFAULT_FRICTION_SMOOTHING  # ω_ε of c tanh(φ̇/ω_ε) [rad/s]

    def as_dict(self) -> dict:
        return asdict(self)

    @property
    def has_friction(self) -> bool:
        return self.wheel_friction != (0.0, 0.0)

    @property
    def wheel_mass(self) -> float:
        """2 J_w/r²: the wheels' inertia as a mass along v [kg]."""
        return 2.0 * self.wheel_inertia / (self.wheel_radius * self.wheel_radius)

    @property
    def wheel_spin_inertia(self) -> float:
        """2 J_w L²/r²: the wheels' inertia about the vertical as the robot turns [kg·m²]."""
        return self.wheel_mass * self.half_track * self.half_track

    @property
    def effective_mass(self) -> float:
        """m_t + 2 J_w/r²: the mass that the wheel torques accelerate along v [kg]."""
        return self.mass + self.wheel_mass

    def wheel_speeds(self, v: float, omega: float) -> tuple[float, float]:
        """φ̇_R, φ̇_L = (v ± L ω)/r [rad/s]."""
        r, L = self.wheel_radius, self.half_track
        return (v + L * omega) / r, (v - L * omega) / r

    def friction_rate(self) -> float:
        """The fastest decay rate [1/s] that the gear friction gives v or ω near rest, where its slope is
        c/ω_ε + b: 2 slope/(r² (m_t + 2 J_w/r²)) along v, 2 slope L²/(r² (I − m_t d² + 2 J_w L²/r²)) about the
        vertical (the smaller, appendix, inertia of the two variants)."""
        coulomb, viscous = self.wheel_friction
        slope = coulomb / self.friction_smoothing + viscous
        r, L = self.wheel_radius, self.half_track
        about = self.inertia - self.mass * self.com_offset**2 + self.wheel_spin_inertia
        return max(2.0 * slope / (r * r * self.effective_mass), 2.0 * slope * L * L / (r * r * about))

    def check_step(self, dt: float) -> None:
        """Refuse a dt too coarse for RK4 on the smoothed gear friction (dt · rate <= MAX_FRICTION_STEP)."""
        rate = self.friction_rate()
        if dt * rate > MAX_FRICTION_STEP:
            raise SpecError("dt", dt, f"the gear friction (wheel_friction {list(self.wheel_friction)}, "
                            f"friction_smoothing {self.friction_smoothing:g} rad/s) decays v or ω at "
                            f"{rate:.4g} 1/s near rest and needs dt <= {MAX_FRICTION_STEP / rate:.3g} s; "
                            "or raise friction_smoothing")

    def friction_torque(self, wheel_speed: float) -> float:
        """The gear friction τ_f = c tanh(φ̇/ω_ε) + b φ̇ of one wheel turning at φ̇ [N·m]."""
        coulomb, viscous = self.wheel_friction
        return coulomb * math.tanh(wheel_speed / self.friction_smoothing) + viscous * wheel_speed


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
    """(v̇, ω̇) in closed form; what the compiled kernel integrates.

    With wheel inertia and gear friction: (m_t + 2 J_w/r²) v̇ = (τ'_r + τ'_l)/r and
    (I − m_t d² + 2 J_w L²/r²) ω̇ = L (τ'_r − τ'_l)/r, τ'_j = τ_j − τ_f(φ̇_j) (`text`: I in place of
    I − m_t d², with its Coriolis terms).
    """
    m, d, r, L, I = p.mass, p.com_offset, p.wheel_radius, p.half_track, p.inertia
    if p.has_friction:
        speed_r, speed_l = p.wheel_speeds(v, omega)
        tau_r, tau_l = tau_r - p.friction_torque(speed_r), tau_l - p.friction_torque(speed_l)
    m_v, spin = p.effective_mass, p.wheel_spin_inertia
    if variant == "appendix":
        return (tau_r + tau_l) / (r * m_v), L * (tau_r - tau_l) / (r * (I - m * d * d + spin))
    # eq. 3.88: m v̇ − m d ω² = (τ_r + τ_l)/r,  I ω̇ + m d ω v = L (τ_r − τ_l)/r
    return (((tau_r + tau_l) / r + m * d * omega * omega) / m_v,
            (L * (tau_r - tau_l) / r - m * d * omega * v) / (I + spin))
