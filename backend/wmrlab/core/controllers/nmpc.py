"""Nonlinear model predictive control: at each control instant, the torques that minimise the predicted
tracking error over a horizon on the nominal model, within the torque, current and voltage limits.

The problem (`wmrlab.core.nmpc.solver`) is built once per run and solved with warm start at the scenario's
control rate, from the state the pending commands carry the plant to under `[control] delay`
(`wmrlab.core.nmpc.delay`); without `[control] rate` it re-plans every CONTINUOUS_PERIOD (20 ms) and holds its torque between. Its settings are its gains, tunable like any
others: `horizon` [s], `steps` (intervals, rounded), and the weights on pose, heading, velocity and torque.
Its velocity command (v_c, ω_c), recorded and, on a velocity servo, sent as the wheel-speed setpoints
(v_c ± L ω_c)/r, is the velocity its plan reaches at the end of the first interval (horizon/steps later): the
velocity it wants the robot to have next. Needs CasADi. Defaults (0.6 s in 15 intervals): on the thesis robot
under τ_max = 20.45 N·m at 50 Hz, linear reference from rest, 10 s, RMS e_pose 0.473 m (the physical bound is
0.304 m).
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import replace

from wmrlab.core.controllers.base import Gain
from wmrlab.core.controllers.python_law import python_controller

_RECORDERS: list[list] = []
CONTINUOUS_PERIOD = 0.02  # s: how often NMPC re-plans in a setup without [control] rate (50 Hz)


@contextmanager
def recording_laws() -> Iterator[list]:
    """A list that receives every NmpcLaw made in this block (its `solver.solve_times` for `wmrlab bench`)."""
    laws: list = []
    _RECORDERS.append(laws)
    try:
        yield laws
    finally:
        _RECORDERS.remove(laws)


class NmpcLaw:
    """The NMPC of one run of `setup` (the PythonLaw protocol); `solver.solve_times`: each solve's time;
    `command`: the (v_c, ω_c) of the last plan's first interval end."""

    compensates_delay = True  # predict over the commands still pending under [control] delay

    def __init__(self, setup):
        from wmrlab.core.nmpc.delay import PendingCommands
        from wmrlab.core.nmpc.settings import NmpcSettings
        from wmrlab.core.nmpc.solver import NmpcSolver

        g = setup.gains
        self.settings = NmpcSettings(horizon=g.horizon, steps=int(round(g.steps)), w_pose=g.w_pose,
                                     w_heading=g.w_heading, w_velocity=g.w_velocity, w_torque=g.w_torque)
        # the nominal model's equations with the limit the actuators apply (the plant's, as the loop clips)
        robot = replace(setup.robot, torque_limit=setup.plant_params.torque_limit)
        self.solver = NmpcSolver(robot, setup.actuator, setup.dynamics, self.settings, setup.trajectory)
        # called at every dt without a control rate: re-plan every CONTINUOUS_PERIOD, hold the torque between
        self.period = 0.0 if setup.control.sampled else max(CONTINUOUS_PERIOD, setup.dt)
        delay = setup.control.delay if self.compensates_delay else 0
        period = setup.control.steps_per_sample(setup.dt) * setup.dt if delay else 0.0
        self.pending = PendingCommands(robot, setup.dynamics, period, delay)
        for laws in _RECORDERS:
            laws.append(self)

    def reset(self) -> None:
        self.solver.reset()
        self.pending.reset()
        self._next, self._held = 0.0, (0.0, 0.0)
        self.command = (0.0, 0.0)

    def step(self, t, pose, velocity, reference):
        if t + 1e-9 >= self._next:
            lead = self.pending.delay * self.pending.period
            self._held = self.solver.step(t + lead, self.pending.ahead((*pose, *velocity)), reference[2])
            self.pending.sent(self._held)
            self.command = self.solver.next_velocity
            self._next = t + self.period
        return self._held


CONTROLLER = python_controller(
    name="nmpc",
    label="NMPC",
    colour="#CC79A7",
    gains=(
        Gain("horizon", "T_h", "s", 0.6, (0.2, 3.0), "prediction horizon"),
        Gain("steps", "N", "1", 15.0, (4.0, 60.0), "control intervals in the horizon (rounded)"),
        Gain("w_pose", "w_p", "1/m²", 100.0, (0.0, 1000.0), "weight on |p − p_r|²"),
        Gain("w_heading", "w_\\theta", "1/rad²", 10.0, (0.0, 1000.0), "weight on 2 (1 − cos(θ − θ_r))"),
        Gain("w_velocity", "w_v", "s²/m²", 1.0, (0.0, 100.0), "weight on (v − v_r)² + (ω − ω_r)²"),
        Gain("w_torque", "w_\\tau", "1", 0.01, (0.0, 10.0), "weight on (τ_r² + τ_l²)/τ_max²"),
    ),
    make=NmpcLaw,
    equations=("eqs. 3.62–3.67 (nominal model)", "multiple shooting, RK4", "IPOPT with warm start"),
    description="Nonlinear MPC on the nominal model within the torque, current and voltage limits (CasADi)",
)
