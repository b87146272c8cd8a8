"""`plant.engine` as a campaign axis: every sample in wmrlab's own model and in MuJoCo, each row the simulation
of its own scenario."""

from __future__ import annotations

import json

import pytest

from wmrlab.campaigns import CampaignSpec, run_campaign
from wmrlab.campaigns.quantities import apply_to_scenario, apply_to_setup, base_value
from wmrlab.core import simulate
from wmrlab.core.engines.spec import ENGINES
from wmrlab.scenario import ScenarioSpec, SpecValidationError

BASE = {"controller": "bsc", "robot": "turtlebot3_burger", "duration": 1.0, "trajectory": {"type": "circle"},
        "control": {"rate": 30.0}}
SWEEP = {"name": "both engines", "base": BASE,
         "vary": {"plant": {"engine": {"values": ["wmrlab", "mujoco"]},
                            "mass": {"percent": [0.0, 20.0]}}}}


def test_the_engine_enters_a_setup_and_a_scenario_alike():
    spec = ScenarioSpec.parse(BASE)
    assert base_value("plant.engine", spec.normalised()) == ENGINES.index("wmrlab")
    mujoco = float(ENGINES.index("mujoco"))
    setup = apply_to_setup(spec.to_setup(), {"plant.engine": mujoco})
    again = ScenarioSpec.parse(apply_to_scenario(spec.normalised(), {"plant.engine": mujoco})).to_setup()
    assert setup.engine == again.engine and setup.engine.name == "mujoco"
    # and back: a base in MuJoCo (with its fields) run in wmrlab's own model
    in_mujoco = ScenarioSpec.parse({**BASE, "plant": {"engine": "mujoco", "friction": 0.5}})
    assert base_value("plant.engine", in_mujoco.normalised()) == mujoco
    own = ScenarioSpec.parse(apply_to_scenario(in_mujoco.normalised(), {"plant.engine": 0.0})).to_setup()
    assert own.engine is None and apply_to_setup(in_mujoco.to_setup(), {"plant.engine": 0.0}).engine is None
    assert apply_to_setup(in_mujoco.to_setup(), {"plant.engine": mujoco}).engine.friction == 0.5


def test_a_sweep_runs_in_both_engines_each_row_its_own_scenarios_run():
    result = run_campaign(CampaignSpec.parse(SWEEP))
    table = result.arrays
    assert table.samples == 4 and table.grid_names == ("plant.mass", "plant.engine")
    engines = set()
    for sample in range(4):
        document = json.loads(json.dumps(result.scenario(sample, 0)))
        setup = ScenarioSpec.parse(document).to_setup()
        engines.add(setup.engine.name if setup.engine else "wmrlab")
        assert table.sample_metrics(0, sample) == simulate(setup).metrics.as_dict(), sample
    assert engines == {"wmrlab", "mujoco"}
    rms = [table.sample_metrics(0, s)["rms_epose"] for s in range(2)]  # the base mass in both engines
    assert rms[0] != rms[1]


@pytest.mark.parametrize("values, message", [(["bullet"], "wmrlab"), (["mujoco", "mujoco"], "each engine once")])
def test_an_unknown_or_repeated_engine_is_refused_naming_the_field(values, message):
    with pytest.raises(SpecValidationError) as error:
        CampaignSpec.parse({**SWEEP, "vary": {"plant": {"engine": {"values": values}}}})
    assert "vary.plant.engine" in str(error.value) and message in str(error.value)
