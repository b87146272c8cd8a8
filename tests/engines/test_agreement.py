"""MuJoCo and wmrlab's own model of the same TurtleBot3 Burger under the same sampled controller: they agree
where the wheels roll and disagree where they must slip."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from wmrlab.core.control_rate import SampledControl
from wmrlab.core.engines.spec import PlantEngine
from wmrlab.core.gains import gains_for
from wmrlab.core.setup import SimulationSetup
from wmrlab.core.simulate import simulate
from wmrlab.core.trajectories import Circle
from wmrlab.scenario.robots.turtlebot3_burger import PRESET

DT = 1.0 / 990.0  # 33 steps per sample of the 30-Hz controller
GENTLE = Circle(radius=0.5, omega=0.2)  # 0.1 m/s, half the Burger's top speed


def _pair(friction: float, gains):
    own = SimulationSetup("bsc", gains=gains, duration=10.0, dt=DT, robot=PRESET.robot, trajectory=GENTLE,
                          control=SampledControl(30.0))
    return simulate(replace(own, engine=PlantEngine(friction=friction))), simulate(own)


def _gap_over_distance(a, b) -> float:
    """The largest distance between the two robots over the run, over the distance the second travels."""
    n = min(len(a.series), len(b.series))
    gap = np.hypot(a["x"][:n] - b["x"][:n], a["y"][:n] - b["y"][:n]).max()
    return gap / np.hypot(np.diff(b["x"]), np.diff(b["y"])).sum()


def test_on_a_gentle_reference_with_friction_1_the_two_plants_agree_within_1_percent_of_the_distance():
    mj, own = _pair(1.0, gains_for("bsc"))
    assert not mj.metrics.diverged and len(mj.series) == len(own.series)
    assert _gap_over_distance(mj, own) < 0.01
    assert mj.metrics.rms_epose == pytest.approx(own.metrics.rms_epose, rel=0.2)
    # the wheels carry the weight the caster does not: the centre of mass is behind the axle
    load = mj["load_r"][-1] + mj["load_l"][-1]
    assert 0.2 * 9.81 * PRESET.robot.mass < load < 0.9 * 9.81 * PRESET.robot.mass


def test_with_friction_0_1_and_aggressive_gains_the_wheels_slip_and_the_plants_part():
    aggressive = gains_for("bsc", kx=100.0, ky=100.0, kth=100.0, k1=100.0, k2=100.0)
    slipping, own = _pair(0.1, aggressive)
    rolling, _ = _pair(1.0, gains_for("bsc"))
    def median_slip(run):
        return np.median(run["slip_r"] + run["slip_l"])

    assert median_slip(slipping) > 10 * median_slip(rolling)
    assert np.percentile(slipping["slip_r"], 95) > 0.5
    assert _gap_over_distance(slipping, own) > 0.1


def test_a_sampled_run_in_mujoco_has_the_realistic_runs_metrics_and_a_batch_their_layout():
    from wmrlab.core.gains import gains_vector
    from wmrlab.core.metrics import MachineMetrics
    from wmrlab.core.simulate import simulate_batch

    setup = replace(SimulationSetup("bsc", duration=1.0, dt=DT, robot=PRESET.robot, trajectory=GENTLE,
                                    control=SampledControl(30.0)), engine=PlantEngine())
    single = simulate(setup)
    assert isinstance(single.metrics, MachineMetrics) and single.metrics.peak_current == 0.0
    rows = np.stack([gains_vector(setup.gains), gains_vector(gains_for("bsc", kx=5.0))])
    batch = simulate_batch(setup, rows)
    assert batch["rms_epose"][0] == pytest.approx(single.metrics.rms_epose, rel=1e-12)
    assert batch["rms_epose"][1] != batch["rms_epose"][0] and "torque_limit_time" in batch.names


def test_the_thesis_robot_agrees_too_its_centre_of_mass_ahead_of_the_axle():
    from wmrlab.core.robot import RobotParams

    robot = RobotParams(torque_limit=20.45)  # Table 3.1, d = 0.1 m ahead, with the motor's stall torque
    own = SimulationSetup("bsc_npid", duration=20.0, robot=robot, trajectory=Circle(radius=2.0, omega=0.1))
    mj = simulate(replace(own, engine=PlantEngine()))
    assert not mj.metrics.diverged
    assert _gap_over_distance(mj, simulate(own)) < 0.01
