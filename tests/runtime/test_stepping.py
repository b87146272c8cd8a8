"""The stepping runtime against the realistic loop: fed a sampled run's measured samples, it returns the torque
commands that run held, for every built-in controller, at delay 0 and 1, with encoders."""

from __future__ import annotations

import math

import numpy as np
import pytest

from wmrlab.core import controllers
from wmrlab.core.control_rate import SampledControl
from wmrlab.core.robot import RobotParams
from wmrlab.core.runtime import SteppingController, reference_at
from wmrlab.core.sensors import Sensors
from wmrlab.core.setup import SimulationSetup
from wmrlab.core.simulate import reference_table, simulate
from wmrlab.core.trajectories import Eight
from wmrlab.errors import SpecError

RATE = 250.0  # Hz: 4 steps of 1 ms per sample
LIMIT = 1000.0  # N·m: the torque limit clips some commands (and keeps BSC+PID's thesis gains stable at 250 Hz)


def sampled_setup(name: str, delay: int) -> SimulationSetup:
    return SimulationSetup(name, trajectory=Eight(), duration=0.6, initial_pose=(0.02, -0.01, 2.4),
                           robot=RobotParams(torque_limit=LIMIT), control=SampledControl(RATE, delay=delay), sensors=Sensors(encoder_ticks=4096))


def replay(setup: SimulationSetup, output: str = "torque"):
    """(the runtime's commands at every sample, the run's held commands from `delay` samples later, the run)."""
    run = simulate(setup)
    per_sample = setup.control.steps_per_sample(setup.dt)
    ref = reference_table(setup.trajectory, setup.dt, setup.steps)
    runtime = SteppingController(setup, output=output)
    rows = np.arange(0, len(run.series), per_sample)
    out = np.array([runtime.step(run["t"][k], (run["x"][k], run["y"][k], run["theta"][k]),
                                 (run["v_m"][k], run["omega_m"][k]), ref[2 * k]) for k in rows])
    delayed = rows[setup.control.delay:]
    held = np.column_stack([run["tau_c_r"][delayed], run["tau_c_l"][delayed]])
    return out[:len(delayed)], held, run


@pytest.mark.parametrize("delay", [0, 1])
@pytest.mark.parametrize("name", [c.name for c in controllers.built_in()])
def test_runtime_reproduces_the_held_commands(name, delay):
    out, held, run = replay(sampled_setup(name, delay))
    assert len(held) >= 140 and not run.metrics.diverged
    assert np.sum(np.abs(held).max(axis=1) < LIMIT) >= 5  # commands of the law itself, not only the limit's
    np.testing.assert_allclose(out, held, rtol=1e-12, atol=1e-12)


def test_reset_starts_the_states_again():
    setup = sampled_setup("bsc_npid", 0)
    first, _, _ = replay(setup)
    runtime = SteppingController(setup)
    ref = reference_at(setup.trajectory, 0.0)
    runtime.step(0.0, (0.3, 0.2, 0.1), (0.1, 0.0), ref)
    runtime.step(0.01, (0.3, 0.2, 0.1), (0.1, 0.0), ref)  # integrators and filters now non-zero
    runtime.reset()
    again = runtime.step(0.0, (0.02, -0.01, 2.4), (0.0, 0.0), reference_table(setup.trajectory, setup.dt, 1)[0])
    np.testing.assert_allclose(again, first[0], rtol=1e-12)


def test_wheel_speed_output_is_the_kinematic_command_over_the_wheels():
    setup = sampled_setup("bsc_pid", 0)
    speeds, _, run = replay(setup, output="wheel_speed")
    rows = np.arange(0, len(run.series), setup.control.steps_per_sample(setup.dt))[:len(speeds)]
    r, half_track = setup.robot.wheel_radius, setup.robot.half_track
    vc, wc = run["v_c"][rows], run["omega_c"][rows]
    np.testing.assert_allclose(speeds[:, 0], (vc + half_track * wc) / r, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(speeds[:, 1], (vc - half_track * wc) / r, rtol=1e-12, atol=1e-12)


def test_period_is_the_sample_period_or_the_step():
    assert SteppingController(sampled_setup("bsc", 0)).period == pytest.approx(1.0 / RATE, rel=1e-15)
    assert SteppingController(SimulationSetup("bsc", dt=0.002)).period == 0.002


def test_reference_at_is_the_table_row():
    setup = sampled_setup("bsc", 0)
    table = reference_table(setup.trajectory, setup.dt, setup.steps)
    for k in (0, 137, 600):
        row = reference_at(setup.trajectory, k * setup.dt)
        assert math.remainder(row[2] - table[2 * k, 2], 2 * math.pi) == pytest.approx(0.0, abs=1e-12)
        np.testing.assert_allclose(np.delete(row, 2), np.delete(table[2 * k], 2), rtol=1e-12, atol=1e-12)


def test_an_unknown_output_is_refused():
    with pytest.raises(SpecError, match="output.*allowed: torque, wheel_speed"):
        SteppingController(sampled_setup("bsc", 0), output="voltage")
