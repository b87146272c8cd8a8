"""The wheels' inertia and gear friction in the twins, from energy and virtual work, not from the kernel.

The wheel angles' rates are φ̇ = Ēᵀ w (the transpose of the input matrix: the virtual work of the wheel
torques τᵀ δφ equals (Ē τ)ᵀ δw). Each wheel's kinetic energy ½ J_w φ̇_j² then adds J_w Ē Ēᵀ to H̄, and the
gear friction τ_f,j = c tanh(φ̇_j/ω_ε) + b φ̇_j is subtracted from each wheel torque.
"""

from __future__ import annotations

import numpy as np

from wmrlab.core.robot import RobotParams


def wheel_rates(E_bar: np.ndarray, v: float, omega: float) -> np.ndarray:
    """φ̇_R, φ̇_L = Ēᵀ (v, ω)."""
    return E_bar.T @ np.array([v, omega])


def wheel_inertia_matrix(p: RobotParams, E_bar: np.ndarray) -> np.ndarray:
    """The wheels' share of the reduced inertia matrix, J_w Ē Ēᵀ."""
    return p.wheel_inertia * (E_bar @ E_bar.T)


def gear_friction(p: RobotParams, rates: np.ndarray) -> np.ndarray:
    """τ_f per wheel at the wheel rates φ̇."""
    coulomb, viscous = p.wheel_friction
    return coulomb * np.tanh(rates / p.friction_smoothing) + viscous * rates


def accelerations(p: RobotParams, matrices: tuple, v: float, omega: float, tau: np.ndarray) -> np.ndarray:
    """ẇ from (H̄ + J_w Ē Ēᵀ) ẇ + C̄ w = Ē (τ − τ_f(φ̇)), solved with `np.linalg.solve`."""
    H_bar, C_bar, E_bar = matrices
    w = np.array([v, omega])
    load = tau - gear_friction(p, wheel_rates(E_bar, v, omega))
    return np.linalg.solve(H_bar + wheel_inertia_matrix(p, E_bar), E_bar @ load - C_bar @ w)


def inverse_torque(p: RobotParams, matrices: tuple, v: float, omega: float, u: np.ndarray) -> np.ndarray:
    """The torques that give ẇ = u in the model of `p`: Ē⁻¹ ((H̄ + J_w Ē Ēᵀ) u + C̄ w) + τ_f(φ̇)."""
    H_bar, C_bar, E_bar = matrices
    w = np.array([v, omega])
    tau = np.linalg.solve(E_bar, (H_bar + wheel_inertia_matrix(p, E_bar)) @ u + C_bar @ w)
    return tau + gear_friction(p, wheel_rates(E_bar, v, omega))
