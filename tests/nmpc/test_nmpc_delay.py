"""NMPC under `[control] delay`: it predicts over the commands still pending, and tracks better for it."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from tests.nmpc.test_nmpc import rk4
from wmrlab.core import Linear, RobotParams, SimulationSetup, simulate
from wmrlab.core.control_rate import SampledControl
from wmrlab.core.controllers.nmpc import NmpcLaw
from wmrlab.core.nmpc.delay import PendingCommands

ROBOT = RobotParams()


def delayed(delay: int) -> SimulationSetup:
    """A 0.3-m offset at 50 Hz, no torque limit, settings that act fast (0.3 s in 20-ms intervals, torque
    almost free): a one-sample delay they do not expect makes them overshoot."""
    setup = SimulationSetup("nmpc", trajectory=Linear(1.0, 0.0), duration=2.0, initial_pose=(0.0, 0.3, 0.0),
                            initial_velocity=(1.0, 0.0), control=SampledControl(50.0, delay=delay))
    return replace(setup, gains=replace(setup.gains, horizon=0.3, steps=15, w_torque=1e-4))


def test_with_a_delay_of_one_sample_the_compensation_tracks_better(monkeypatch):
    on_time = simulate(delayed(0)).metrics.rms_epose
    compensated = simulate(delayed(1)).metrics
    monkeypatch.setattr(NmpcLaw, "compensates_delay", False)
    ignored = simulate(delayed(1)).metrics
    assert not compensated.diverged and compensated.rms_epose < 0.5 * ignored.rms_epose
    assert compensated.rms_epose < 1.1 * on_time  # nearly as if there were no delay


def test_the_pending_commands_carry_the_state_as_the_plant_would():
    """Two pending commands of 20 ms each: the state they carry to matches an independent fine RK4 (0.5-ms
    steps) of the thesis's appendix model holding each torque for its period; with none sent, zero torque."""
    pending = PendingCommands(ROBOT, "appendix", 0.02, 2)
    start = (0.0, 0.0, 0.1, 0.5, 0.2)
    assert pending.ahead(start) != start  # zero torque, yet it moves
    pending.sent((1.0, -0.5))
    pending.sent((2.0, 2.0))
    x = np.asarray(start, dtype=float)
    for torque in ((1.0, -0.5), (2.0, 2.0)):
        for _ in range(40):
            x = _rk4(x, torque, 0.0005)
    assert np.allclose(pending.ahead(start), x, atol=1e-8)
    pending.reset()
    assert np.allclose(pending.ahead(start), _coast(start, 0.04), atol=1e-8)


def _rk4(s, torque, h):
    return rk4(s, torque, h, substeps=1)


def _coast(start, duration):
    x = np.asarray(start, dtype=float)
    for _ in range(int(round(duration / 0.0005))):
        x = _rk4(x, (0.0, 0.0), 0.0005)
    return x
