"""A controller's discrete law one control instant at a time, as the sampled-control layer runs it.

`SteppingController(setup)` holds the controller's discrete states c0..c3 (the PID loops' integrators and
derivative filters) and, at each `step`, evaluates the same compiled `sampled_law` and computed torque
(eq. 4.42, saturated by the torque limit) that `realistic_kernel.run_realistic` evaluates at a sample, with
the setup's nominal model, gains and period T_s. Fed the measurement a run's sampled controller saw, it returns
the command that run computed at that sample; the run applies it `control.delay` samples later and holds it
for one period (the hold and the delay belong to the robot, not to the law).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from wmrlab.core import controllers, kernel
from wmrlab.core.controllers.python_law import velocity_command
from wmrlab.core.gains import gains_vector
from wmrlab.core.setup import SimulationSetup
from wmrlab.core.specialise import kernel_for
from wmrlab.core.trajectories import Trajectory
from wmrlab.core.trajectories.profile import reference_profile
from wmrlab.errors import SpecError

OUTPUTS = ("torque", "wheel_speed")


class SteppingController:
    """The discrete control law of `setup`'s controller, stepped by the caller.

    Parameters
    ----------
    setup : SimulationSetup
        Controller, gains, nominal model (`robot`), torque limit, N and Δ, and the control rate: T_s is
        ``1/control.rate``, or ``dt`` for a continuous setup.
    output : {"torque", "wheel_speed"}
        ``"torque"``: the wheel torques (τ_r, τ_l) [N·m] of eq. 4.42; ``"wheel_speed"``: the kinematic law's
        wheel-speed setpoints φ̇_{r,l} = (v_c ± L ω_c)/r [rad/s] with the nominal r, L.

    Attributes
    ----------
    period : float
        T_s [s]: the interval at which `step` is meant to be called.
    provenance : str
        Where the law and its gains came from (a scenario, a run, a tuning), for exports.
    """

    def __init__(self, setup: SimulationSetup, output: str = "torque"):
        if output not in OUTPUTS:
            raise SpecError("output", output, f"allowed: {', '.join(OUTPUTS)}")
        self.setup, self.output = setup, output
        self.provenance = f"controller {setup.controller}"
        self.controller = controllers.get(setup.controller)
        self.period = setup.control.period if setup.control.sampled else setup.dt
        from wmrlab.core.simulate import kernel_parameters

        self._G = gains_vector(setup.gains)
        self._P = kernel_parameters(setup)
        self._radius, self._half_track = setup.robot.wheel_radius, setup.robot.half_track
        self._python = None
        if self.controller.python_law is not None:
            self._python = self.controller.python_law(setup)
        else:
            self._step = _fused_step(self.controller)
        self.reset()

    def reset(self) -> None:
        """The controller's states to zero, as at the start of a run."""
        self._states = np.zeros(4)
        self.command = (0.0, 0.0)  # (v_c, ω_c) of the last step
        if self._python is not None:
            self._python.reset()

    def step(self, t: float, pose, velocity, reference) -> tuple[float, float]:
        """The command at the control instant t [s].

        Parameters
        ----------
        t : float
            Time [s] of this control instant.
        pose : sequence of 3 floats
            Measured (x [m], y [m], θ [rad]).
        velocity : sequence of 2 floats
            Measured (v [m/s], ω [rad/s]).
        reference : sequence of 7 floats
            (x_r, y_r, θ_r, v_r, ω_r, v̇_r, ω̇_r) at t, as `reference_at` gives it.

        Returns
        -------
        tuple of 2 floats
            (τ_r, τ_l) [N·m], or wheel speeds (φ̇_r, φ̇_l) [rad/s] with ``output="wheel_speed"``.
        """
        x, y, th = pose
        v, w = velocity
        xr, yr, thr, vr, wr, vrd, wrd = reference
        if self._python is not None:
            torques = self._python.step(float(t), (float(x), float(y), float(th)), (float(v), float(w)),
                                        tuple(float(r) for r in reference))
            wanted = ("output", "wheel_speed", "torque") if self.output == "wheel_speed" else None
            self.command = velocity_command(self._python, self.setup.controller, reference, wanted)
            if self.output == "wheel_speed":
                return wheel_speeds(*self.command, self._radius, self._half_track)
            return float(torques[0]), float(torques[1])
        tau_r, tau_l, vc, wc = self._step(self._states, float(t), float(x), float(y), float(th), float(v), float(w),
                                          float(xr), float(yr), float(thr), float(vr), float(wr), float(vrd),
                                          float(wrd), self._G, self._P, self.period)
        self.command = (vc, wc)
        if self.output == "wheel_speed":
            return wheel_speeds(vc, wc, self._radius, self._half_track)
        return tau_r, tau_l

    def reference_at(self, t: float) -> tuple[float, ...]:
        """The reference row of the setup's trajectory at t [s] (`reference_at`)."""
        return reference_at(self.setup.trajectory, t)

    @property
    def torque_limit(self) -> float:
        """The saturation of the torque output [N·m] (inf: none)."""
        return float(self._P[kernel.P_TORQUE_LIMIT])


_FUSED: dict = {}


def _fused_step(controller) -> object:
    """One compiled call per control instant: the controller's sampled law (its states c updated in place) and
    the computed torque, as the realistic loop evaluates them at a sample; compiled once per process."""
    entry = _FUSED.get(controller.name)
    if entry is not None and entry[0] is controller:
        return entry[1]
    loop = kernel_for(controller)
    law, torque = loop.sampled_law, loop._computed_torque

    @njit
    def step(c, t, x, y, th, v, w, xr, yr, thr, vr, wr, vrd, wrd, G, P, T_s):
        u1, u2, vc, wc, c0, c1, c2, c3 = law(t, x, y, th, v, w, c[0], c[1], c[2], c[3], xr, yr, thr, vr, wr, vrd,
                                             wrd, G, P, T_s)
        c[0], c[1], c[2], c[3] = c0, c1, c2, c3
        tau_r, tau_l = torque(u1, u2, v, w, P)
        return tau_r, tau_l, vc, wc

    _FUSED[controller.name] = (controller, step)
    return step


def reference_at(trajectory: Trajectory, t: float) -> tuple[float, ...]:
    """(x_r, y_r, θ_r, v_r, ω_r, v̇_r, ω̇_r) of `trajectory` at t [s] (eqs. 4.1–4.4), θ_r in (−π, π].

    The heading of a table built over [0, t] may differ by whole turns; every law reads it through the
    wrapped error or its sine and cosine.
    """
    row = reference_profile(trajectory, np.array([float(t)]))[0]
    if not np.isfinite(row).all():
        raise SpecError("t", t, "the reference and its derivatives must be finite there")
    return tuple(float(value) for value in row)


def wheel_speeds(v: float, w: float, radius: float, half_track: float) -> tuple[float, float]:
    """φ̇_r, φ̇_l [rad/s] of body velocities (v, ω) with wheel radius r and half track L."""
    return (v + half_track * w) / radius, (v - half_track * w) / radius

