"""The physical bound: the smallest RMS e_pose any controller can reach under the wheels' torque limit.

Along its heading the robot is a double integrator: the axle centre moves at v with
|v̇| ≤ A = 2 τ_max/(r m_v), m_v = m_t + 2 J_w/r² (appendix model, v̇ = (τ_r + τ_l)/(r m_v)). The tracked point
p = axle + d (cos θ, sin θ) also moves by turning: |ω̇| ≤ B = 2 L τ_max/(r I_ω),
I_ω = I − m_t d² + 2 J_w L²/r².
From p's start p_0 the distance it can have covered by t is therefore at most

    reach(t) = (|v_0| + d |ω_0|) t + A* t²/2,   A* = max(A, d B),

since |v̇| + d |ω̇| over the torque box |τ_r|, |τ_l| ≤ τ_max is largest at a corner, and the gear friction
only ever opposes v and ω. Hence at every sample, for any controller,

    e_pose(t_k) ≥ |p_r(t_k) − p_0| − reach(t_k)   (and ≥ 0),

and the RMS of this floor over the run's samples bounds RMS e_pose from below. It is the optimum of the convex
problem "minimise the RMS of the along-track shortfall (|p_r − p_0| − s)₊ over every admissible arc length s,
|s̈| ≤ A*": each term falls as s_k grows and full acceleration from the start maximises every s_k at once, so
the optimum is in closed form. On a straight reference through p_0 it is exactly the along-track error of the
double integrator chasing the reference's arc length; on a curved one |p_r − p_0| is a chord, and the bound is
looser (often 0 for a reference that starts where the robot does).

A disturbance torque τ_d on both wheels adds |τ_d|max to τ_max along v. The bound does not apply (returns no
figure, with the reason) without a torque limit, with the `text` dynamics (its centripetal term m_t d ω² in v̇
has no torque bound) or with another physics engine (slip). With DC motors τ_max is the drive's N_g k_m I_max.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from wmrlab.core.motor import Actuator
from wmrlab.core.robot import RobotParams
from wmrlab.core.setup import SimulationSetup
from wmrlab.core.simulate import reference_table


@dataclass(frozen=True)
class PhysicalBound:
    """The bound of the module docstring for one scenario.

    Attributes
    ----------
    rms_epose : float or None
        The lower bound on RMS e_pose [m]; None when the bound does not apply (`reason` says why).
    torque_limit : float or None
        τ_max per wheel [N·m] the bound assumes (disturbance included).
    acceleration_limit : float or None
        A* [m/s²], the fastest the tracked point's reach can grow.
    catch_up_time : float or None
        The last sample time [s] at which the floor is above 0 (0 when it never is).
    reason : str
        Why the bound does not apply ("" when it does).
    """

    rms_epose: float | None
    torque_limit: float | None = None
    acceleration_limit: float | None = None
    catch_up_time: float | None = None
    reason: str = ""

    @property
    def applies(self) -> bool:
        return self.rms_epose is not None

    def ratio(self, rms_epose: float) -> float | None:
        """How many times the bound a run's RMS e_pose is (None when the bound is 0 or does not apply)."""
        if not self.applies or self.rms_epose <= 0.0 or not math.isfinite(rms_epose):
            return None
        return rms_epose / self.rms_epose

    def describe(self, rms_epose: float | None = None) -> str:
        """"bound ≥ 0.305 m; this run is 1.56× the bound", or why there is no bound."""
        if not self.applies:
            return f"no physical bound: {self.reason}"
        text = f"bound ≥ {self.rms_epose:.3f} m"
        ratio = None if rms_epose is None else self.ratio(rms_epose)
        return text if ratio is None else f"{text}; this run is {ratio:.2f}× the bound"

    def as_dict(self) -> dict:
        return {"rms_epose": self.rms_epose, "torque_limit": self.torque_limit,
                "acceleration_limit": self.acceleration_limit, "catch_up_time": self.catch_up_time,
                "reason": self.reason}


def wheel_torque_limit(setup: SimulationSetup) -> float | None:
    """τ_max per wheel [N·m] of the plant: `torque_limit_of(plant, actuator)`."""
    return torque_limit_of(setup.plant_params, setup.actuator)


def torque_limit_of(robot: RobotParams, actuator: Actuator) -> float | None:
    """τ_max per wheel [N·m]: the robot's torque limit and, with DC motors, the drive's N_g k_m I_max (None
    without either)."""
    limits = [robot.torque_limit, actuator.stall_torque if actuator.is_motor else None]
    limits = [v for v in limits if v is not None and math.isfinite(v)]
    return min(limits) if limits else None


def not_applicable_reason(setup: SimulationSetup) -> str:
    """Why the bound cannot be stated for this setup ("" when it can)."""
    if wheel_torque_limit(setup) is None:
        return "the wheel torque is not limited (set robot.torque_limit or a DC motor)"
    if setup.dynamics != "appendix":
        return "the text dynamics' centripetal term m_t d ω² drives v beyond the torque limit"
    if setup.engine is not None:
        return "another physics engine simulates the plant (wheels may slip)"
    return ""


def acceleration_limit(setup: SimulationSetup) -> float:
    """A* = max(2 τ/(r m_v), d · 2 L τ/(r I_ω)) [m/s²] with τ = τ_max + the disturbance's amplitude."""
    p = setup.plant_params
    tau = wheel_torque_limit(setup) + abs(setup.disturbance.amplitude)
    along = 2.0 * tau / (p.wheel_radius * p.effective_mass)
    turning_inertia = p.inertia - p.mass * p.com_offset**2 + p.wheel_spin_inertia
    turning = p.com_offset * 2.0 * p.half_track * tau / (p.wheel_radius * turning_inertia)
    return max(along, abs(turning))


def epose_floor(setup: SimulationSetup) -> np.ndarray:
    """The floor of e_pose at each sample t_k = k·dt, k = 0..steps (the samples the metrics average over)."""
    p = setup.plant_params
    rows = reference_table(setup.trajectory, setup.dt, setup.steps)[::2]
    t = np.arange(rows.shape[0]) * setup.dt
    x0, y0, _ = setup.initial_pose
    v0, w0 = setup.initial_velocity
    distance = np.hypot(rows[:, 0] - x0, rows[:, 1] - y0)
    reach = (abs(v0) + abs(p.com_offset * w0)) * t + 0.5 * acceleration_limit(setup) * t * t
    return np.maximum(distance - reach, 0.0)


def physical_bound(setup: SimulationSetup) -> PhysicalBound:
    """The lower bound on RMS e_pose that no controller beats in this setup (module docstring).

    Parameters
    ----------
    setup : SimulationSetup
        The scenario; its controller and gains play no part.

    Returns
    -------
    PhysicalBound
        The bound, or why it does not apply.
    """
    reason = not_applicable_reason(setup)
    if reason:
        return PhysicalBound(None, reason=reason)
    floor = epose_floor(setup)
    above = np.flatnonzero(floor > 0.0)
    return PhysicalBound(rms_epose=float(np.sqrt(np.mean(floor * floor))),
                         torque_limit=wheel_torque_limit(setup) + abs(setup.disturbance.amplitude),
                         acceleration_limit=acceleration_limit(setup),
                         catch_up_time=float(above[-1] * setup.dt) if above.size else 0.0)
