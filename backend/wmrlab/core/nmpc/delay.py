"""The NMPC's compensation of `[control] delay`: a command computed at t_k acts on [t_{k+D}, t_{k+D+1}), so
the state it acts on is the measured one carried D periods ahead under the D commands still pending (zero
before the first arrives), on the nominal model. The problem is then solved from that predicted state at
t_k + D·T_s (the Smith-predictor idea, exact on the nominal model)."""

from __future__ import annotations

from collections import deque

import numpy as np

from wmrlab.core.nmpc.model import discrete_step
from wmrlab.core.robot import RobotParams


class PendingCommands:
    """The D commands sent but not yet applied, and the state they carry the plant to.

    Parameters
    ----------
    robot : RobotParams
        The nominal model.
    dynamics : str
        "appendix" or "text".
    period : float
        T_s [s], how long each pending command is held.
    delay : int
        D [samples] (0: nothing pending, `ahead` returns the state as measured).
    """

    def __init__(self, robot: RobotParams, dynamics: str, period: float, delay: int):
        self.period, self.delay = period, delay
        self._step = discrete_step(robot, dynamics, period, substeps=4).expand() if delay else None
        self.reset()

    def reset(self) -> None:
        """No command sent yet: the plant holds zero torque until the first arrives."""
        self._queue: deque = deque([(0.0, 0.0)] * self.delay, maxlen=max(self.delay, 1))

    def ahead(self, state: tuple[float, ...]) -> tuple[float, ...]:
        """The state D periods after `state`, under the pending commands in the order they apply."""
        if not self.delay:
            return state
        x = np.asarray(state, dtype=float)
        for torque in self._queue:
            x = np.asarray(self._step(x, torque)).ravel()
        return tuple(float(v) for v in x)

    def sent(self, torque: tuple[float, float]) -> None:
        """Record a command just sent (the oldest pending one is now applied)."""
        if self.delay:
            self._queue.append(torque)
