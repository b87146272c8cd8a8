"""The NMPC's prediction model as CasADi expressions: the nominal robot's equations and its actuator limits.

State (x, y, θ, v, ω) of the tracked point p (d ahead of the axle), wheel torques (τ_r, τ_l):
ẋ = v cos θ − d ω sin θ, ẏ = v sin θ + d ω cos θ, θ̇ = ω and (v̇, ω̇) of
`wmrlab.core.robot.accelerations_closed_form` (either dynamics variant, wheel inertia and gear friction
included).
Limits: |τ_j| ≤ τ_max (the torque limit, and N_g k_m I_max with DC motors) and, with DC motors, the drive's
voltage |R_a τ_j/(N_g k_m) + k_b N_g φ̇_j| ≤ V_max at each interval's start; on a velocity servo its speed
limit on the wheel speeds φ̇_j = (v ± L ω)/r.
"""

from __future__ import annotations

import math

import casadi as ca

from wmrlab.core.motor import Actuator
from wmrlab.core.physical_bound import torque_limit_of
from wmrlab.core.robot import RobotParams


def rates(p: RobotParams, variant: str, state, torque):
    """ẋ of the module docstring (CasADi expressions)."""
    _, _, th, v, w = (state[i] for i in range(5))
    tau_r, tau_l = torque[0], torque[1]
    m, d, r, L, I = p.mass, p.com_offset, p.wheel_radius, p.half_track, p.inertia
    if p.has_friction:
        coulomb, viscous = p.wheel_friction
        for_r, for_l = (v + L * w) / r, (v - L * w) / r
        tau_r = tau_r - coulomb * ca.tanh(for_r / p.friction_smoothing) - viscous * for_r
        tau_l = tau_l - coulomb * ca.tanh(for_l / p.friction_smoothing) - viscous * for_l
    m_v, spin = p.effective_mass, p.wheel_spin_inertia
    if variant == "appendix":
        dv = (tau_r + tau_l) / (r * m_v)
        dw = L * (tau_r - tau_l) / (r * (I - m * d * d + spin))
    else:  # eq. 3.88 with its Coriolis terms
        dv = ((tau_r + tau_l) / r + m * d * w * w) / m_v
        dw = (L * (tau_r - tau_l) / r - m * d * w * v) / (I + spin)
    c, s = ca.cos(th), ca.sin(th)
    return ca.vertcat(v * c - d * w * s, v * s + d * w * c, w, dv, dw)


def discrete_step(p: RobotParams, variant: str, interval: float, substeps: int = 2) -> ca.Function:
    """F(state, torque) → the state one interval later: classical RK4 in `substeps` steps, torque held."""
    state, torque = ca.MX.sym("state", 5), ca.MX.sym("torque", 2)
    h = interval / substeps
    x = state
    for _ in range(substeps):
        k1 = rates(p, variant, x, torque)
        k2 = rates(p, variant, x + 0.5 * h * k1, torque)
        k3 = rates(p, variant, x + 0.5 * h * k2, torque)
        k4 = rates(p, variant, x + h * k3, torque)
        x = x + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
    return ca.Function("F", [state, torque], [x])


def torque_limit(p: RobotParams, actuator: Actuator) -> float:
    """τ_max per wheel [N·m]: the torque limit, the drive's current limit with DC motors (inf without)."""
    limit = torque_limit_of(p, actuator)
    return math.inf if limit is None else limit


def wheel_speeds(p: RobotParams, state):
    """(φ̇_r, φ̇_l) = ((v + L ω)/r, (v − L ω)/r) at a state (or along the columns of states)."""
    v, w = state[3, :], state[4, :]
    return (v + p.half_track * w) / p.wheel_radius, (v - p.half_track * w) / p.wheel_radius


def drive_voltages(p: RobotParams, actuator: Actuator, state, torque):
    """The drive's voltages (u_r, u_l) for a torque at a state: R_a τ/(N_g k_m) + k_b N_g φ̇ per wheel."""
    speeds = wheel_speeds(p, state)
    current = 1.0 / (actuator.gear_ratio * actuator.torque_constant)
    return ca.vertcat(*(actuator.resistance * current * torque[j]
                        + actuator.back_emf_constant * actuator.gear_ratio * speeds[j] for j in range(2)))
