"""The model the identification fits and replays: the wheel torques of a log driven through the reduced
dynamics (appendix variant) with wheel inertia and gear friction, by RK4 at the log's step, the torques at the
half steps from the cubic through the four samples around them, and the kinematics of eq. 3.34 on top.

    m_v v̇ = (τ'_R + τ'_L)/r,   J ω̇ = L (τ'_R − τ'_L)/r,   τ'_j = τ_j − c tanh(φ̇_j/ω_ε) − b φ̇_j,

with m_v = m_t + 2 J_w/r² (the effective mass) and J = I − m_t d² + 2 J_w L²/r² (the effective yaw inertia).
As a rigid body (a robot whose centre of mass is d ahead of the axle, as MuJoCo's plant simulates it), the
terms the appendix model leaves out are added: m_v v̇ = (τ'_R + τ'_L)/r + m_t d ω², J ω̇ = L (τ'_R − τ'_L)/r −
m_t d ω v, with m_t = m_v − 2 J_w/r²; `coupling` = (d, 2 J_w/r²), (0, 0) for the appendix model.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from wmrlab.core.robot import RobotParams


def effective(robot: RobotParams) -> tuple[float, float]:
    """(m_v, J) of a robot: what its wheel torques accelerate along v and about the vertical."""
    return robot.effective_mass, robot.inertia - robot.mass * robot.com_offset**2 + robot.wheel_spin_inertia


def coupling(robot: RobotParams, rigid_body: bool) -> tuple[float, float]:
    """(d, 2 J_w/r²) of `robot` as a rigid body, (0, 0) for the appendix model (see the module)."""
    return (robot.com_offset, robot.wheel_mass) if rigid_body else (0.0, 0.0)


def body_with(base: RobotParams, mass_v: float, yaw: float, coulomb: float, viscous: float) -> RobotParams:
    """`base` with the effective mass and yaw inertia put in through m_t and I (J_w and d kept at the base's,
    which the torques alone cannot separate from them) and the friction (c, b)."""
    from dataclasses import replace

    mass = mass_v - base.wheel_mass
    inertia = yaw + mass * base.com_offset**2 - base.wheel_spin_inertia
    return replace(base, mass=mass, inertia=inertia, wheel_friction=(coulomb, viscous))


@njit(cache=True, inline="always")
def _accel(v, w, tr, tl, mass_v, yaw, c, b, eps, r, L, d, wheel_mass):
    sr, sl = (v + L * w) / r, (v - L * w) / r
    fr = tr - c * math.tanh(sr / eps) - b * sr
    fl = tl - c * math.tanh(sl / eps) - b * sl
    md = (mass_v - wheel_mass) * d  # m_t d: 0 for the appendix model
    return ((fr + fl) / r + md * w * w) / mass_v, (L * (fr - fl) / r - md * w * v) / yaw


@njit(cache=True)
def velocities(dt, tau_r, tau_l, v0, w0, mass_v, yaw, c, b, eps, r, L, d=0.0,
               wheel_mass=0.0):  # pragma: no cover - compiled
    """v, ω at every sample from (v0, ω0) under the sampled torques (RK4, step dt; see the module; d and
    wheel_mass the rigid body's `coupling`)."""
    n = tau_r.size
    v, w = np.empty(n), np.empty(n)
    v[0], w[0] = v0, w0
    for k in range(n - 1):
        tr0, tl0, tr1, tl1 = tau_r[k], tau_l[k], tau_r[k + 1], tau_l[k + 1]
        if 0 < k < n - 2:  # the cubic through four samples at the half step
            trm = (9.0 * (tr0 + tr1) - tau_r[k - 1] - tau_r[k + 2]) / 16.0
            tlm = (9.0 * (tl0 + tl1) - tau_l[k - 1] - tau_l[k + 2]) / 16.0
        else:
            trm, tlm = 0.5 * (tr0 + tr1), 0.5 * (tl0 + tl1)
        a1, b1 = _accel(v[k], w[k], tr0, tl0, mass_v, yaw, c, b, eps, r, L, d, wheel_mass)
        a2, b2 = _accel(v[k] + 0.5 * dt * a1, w[k] + 0.5 * dt * b1, trm, tlm, mass_v, yaw, c, b, eps, r, L,
                        d, wheel_mass)
        a3, b3 = _accel(v[k] + 0.5 * dt * a2, w[k] + 0.5 * dt * b2, trm, tlm, mass_v, yaw, c, b, eps, r, L,
                        d, wheel_mass)
        a4, b4 = _accel(v[k] + dt * a3, w[k] + dt * b3, tr1, tl1, mass_v, yaw, c, b, eps, r, L, d, wheel_mass)
        v[k + 1] = v[k] + dt / 6.0 * (a1 + 2 * a2 + 2 * a3 + a4)
        w[k + 1] = w[k] + dt / 6.0 * (b1 + 2 * b2 + 2 * b3 + b4)
    return v, w


def poses(dt: float, v: np.ndarray, omega: np.ndarray, start: np.ndarray, d: float) -> np.ndarray:
    """x, y, θ at every sample from `start` under eq. 3.34 (ẋ = v cos θ − d ω sin θ, ẏ = v sin θ + d ω cos θ,
    θ̇ = ω) with v, ω linear between samples (θ by the trapezoid, x and y by the midpoint of each step)."""
    theta = start[2] + np.concatenate([[0.0], np.cumsum(0.5 * dt * (omega[1:] + omega[:-1]))])
    mid_theta, mid_v = 0.5 * (theta[1:] + theta[:-1]), 0.5 * (v[1:] + v[:-1])
    mid_w = 0.5 * (omega[1:] + omega[:-1])
    dx = dt * (mid_v * np.cos(mid_theta) - d * mid_w * np.sin(mid_theta))
    dy = dt * (mid_v * np.sin(mid_theta) + d * mid_w * np.cos(mid_theta))
    x = start[0] + np.concatenate([[0.0], np.cumsum(dx)])
    y = start[1] + np.concatenate([[0.0], np.cumsum(dy)])
    return np.column_stack([x, y, theta])
