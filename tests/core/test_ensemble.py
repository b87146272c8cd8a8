"""The ensemble path: heterogeneous setups in one parallel call give each setup's own `simulate()` metrics."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from wmrlab.core import Disturbance, RobotParams, SimulationSetup, simulate
from wmrlab.core.ensemble import simulate_ensemble
from wmrlab.core.gains import gains_for
from wmrlab.core.trajectories import Eight, Linear


def _varied_setups(n: int, seed: int) -> list[SimulationSetup]:
    """Different controllers, poses, plants, nominal models, limits, disturbances and gains on one reference."""
    rng = np.random.default_rng(seed)
    controllers = ("bsc", "bsc_pid", "bsc_npid")
    setups = []
    for i in range(n):
        controller = controllers[i % 3]
        nominal = RobotParams()
        plant = RobotParams(mass=120.0 * rng.uniform(0.8, 1.2), inertia=15.0656 * rng.uniform(0.8, 1.2),
                            com_offset=0.10 * rng.uniform(0.5, 1.5), wheel_radius=0.135 * rng.uniform(0.9, 1.1),
                            half_track=0.33 * rng.uniform(0.9, 1.1),
                            torque_limit=None if i % 4 else float(rng.uniform(50.0, 400.0)))
        setups.append(SimulationSetup(
            controller, gains=gains_for(controller, kx=float(rng.uniform(5.0, 30.0))), trajectory=Eight(),
            duration=1.5, initial_pose=tuple(float(v) for v in rng.uniform(-1.0, 1.0, 3)),
            robot=replace(nominal, mass=float(rng.uniform(110.0, 130.0))), plant=plant,
            disturbance=Disturbance(float(rng.uniform(0.0, 12.0)), float(rng.uniform(0.5, 5.0))),
        ))
    return setups


def test_every_row_equals_its_own_simulation_bit_for_bit():
    setups = _varied_setups(12, seed=3)
    batch = simulate_ensemble(setups)
    assert len(batch) == len(setups)
    for row, setup in zip(batch.to_list(), setups):
        assert row == simulate(setup).metrics


def test_setups_on_different_references_keep_their_order():
    short = SimulationSetup("bsc", trajectory=Linear(), duration=1.0)
    other_dt = replace(short, dt=0.002, controller="bsc_npid", gains=None)
    eight = SimulationSetup("bsc_pid", trajectory=Eight(), duration=1.0, initial_pose=(0.5, -0.5, 1.0))
    longer = replace(short, duration=1.3)
    setups = [eight, short, longer, other_dt, eight, short]
    batch = simulate_ensemble(setups)
    for i, setup in enumerate(setups):
        assert batch.to_list()[i] == simulate(setup).metrics, i
    assert batch["samples"].tolist() == [1001, 1001, 1301, 501, 1001, 1001]


def test_a_diverging_setup_stops_alone():
    good = SimulationSetup("bsc", duration=2.0)
    bad = replace(good, gains=gains_for("bsc", k1=1e5, k2=1e5))
    batch = simulate_ensemble([good, bad, good]).to_list()
    assert batch[1] == simulate(bad).metrics
    assert batch[1].diverged and batch[1].diverged_at < 0.1
    assert not batch[0].diverged and batch[0] == batch[2] == simulate(good).metrics
    assert all(math.isfinite(v) for v in (batch[1].rms_epose, batch[1].itae))


def test_an_empty_ensemble_has_no_rows():
    assert len(simulate_ensemble([])) == 0


@pytest.mark.parametrize("amplitude", [0.0, 6.0])
def test_the_disturbance_and_plant_reach_the_plant_only(amplitude):
    """Same nominal model, different plants: the rows differ exactly when the simulations do."""
    base = SimulationSetup("bsc_npid", duration=2.0, disturbance=Disturbance(amplitude, 2.0))
    heavier = replace(base, plant=RobotParams(mass=132.0))
    rows = simulate_ensemble([base, heavier]).to_list()
    assert rows[0] == simulate(base).metrics and rows[1] == simulate(heavier).metrics
    assert rows[0] != rows[1]
