"""The controller's rate as a campaign quantity: the ensemble's realistic path gives `simulate`'s metrics."""

from dataclasses import replace

import numpy as np
import pytest

from wmrlab.campaigns.quantities import apply_to_scenario, apply_to_setup, base_value
from wmrlab.core.control_rate import SampledControl
from wmrlab.core.ensemble import simulate_ensemble
from wmrlab.core.motor import Actuator
from wmrlab.core.sensors import Sensors
from wmrlab.core.setup import SimulationSetup
from wmrlab.core.simulate import simulate
from wmrlab.scenario import ScenarioSpec


def test_rate_enters_setup_and_scenario_alike():
    spec = ScenarioSpec.parse({"controller": "bsc", "duration": 1.0, "control": {"rate": 100.0, "delay": 1}})
    assert base_value("control.rate", spec.normalised()) == 100.0
    assert base_value("control.rate", ScenarioSpec.parse({"controller": "bsc"}).normalised()) is None
    setup = apply_to_setup(spec.to_setup(), {"control.rate": 250.0})
    again = ScenarioSpec.parse(apply_to_scenario(spec.normalised(), {"control.rate": 250.0})).to_setup()
    assert setup.control == again.control == SampledControl(250.0, 1)


def test_ensemble_of_realistic_and_thesis_setups_equals_single_runs():
    base = SimulationSetup("bsc_npid", duration=1.0, initial_pose=(0.2, 0.1, 0.0))
    setups = [base, replace(base, control=SampledControl(100.0)),
              replace(base, control=SampledControl(200.0, delay=1), actuator=Actuator("dc_motor"),
                      sensors=Sensors(encoder_ticks=4096, pose_noise=(0.01, 0.01, 0.01)), seed=4),
              replace(base, control=SampledControl(50.0), sensors=Sensors(pose_noise=(0.02, 0.0, 0.0)), seed=9)]
    batch = simulate_ensemble(setups)
    for i, setup in enumerate(setups):
        single = simulate(setup).metrics.as_dict()
        row = dict(zip(batch.names, batch.values[i]))
        for name, value in single.items():
            expected = float(value) if value is not None else -1.0
            assert row[name] == pytest.approx(expected, rel=0, abs=0), name
        if not setup.realistic:
            assert np.isnan(row["peak_current"])
