"""The channels the service advertises for a run in MuJoCo are the ones its series holds: the realistic
loop's, then wheel slip and vertical wheel loads."""

from __future__ import annotations

from types import SimpleNamespace

from wmrlab.api.routes.runs import served_channels
from wmrlab.api.series_stream import DERIVED
from wmrlab.core.simulate import simulate
from wmrlab.scenario import ScenarioSpec

SCENARIO = {"controller": "bsc", "robot": "turtlebot3_burger", "duration": 0.2, "plant": {"engine": "mujoco"}}


def test_a_mujoco_run_advertises_exactly_the_channels_it_records_and_the_derived_ones():
    spec = ScenarioSpec.parse(SCENARIO)
    result = simulate(spec.to_setup())
    run = SimpleNamespace(scenario=spec.normalised(), metrics=result.metrics.as_dict())
    advertised = served_channels(run)
    assert {"slip_r", "slip_l", "load_r", "load_l", "i_r", "tau_c_l"} <= set(advertised)
    assert set(advertised) == (set(result.channel_names) - {"t"}) | set(DERIVED)


def test_a_run_in_wmrlabs_own_model_advertises_no_slip():
    spec = ScenarioSpec.parse({**SCENARIO, "plant": {"engine": "wmrlab"}})
    result = simulate(spec.to_setup())
    run = SimpleNamespace(scenario=spec.normalised(), metrics=result.metrics.as_dict())
    assert "slip_r" not in served_channels(run)
    assert set(served_channels(run)) == (set(result.channel_names) - {"t"}) | set(DERIVED)
