"""A scenario's gains are never silently replaced by the defaults when a `controllers` list is simulated: they
are the only controller's, or their own controller's, or the request is refused naming `scenario.gains`."""

from __future__ import annotations

import pytest

from wmrlab.jobs.submission import simulation_specs
from wmrlab.scenario import ScenarioSpec, SpecValidationError

GAINS = {"kx": 3.5, "ky": 41.0, "kth": 2.25}


def test_the_gains_of_a_scenario_without_controller_are_the_only_controllers():
    (spec,) = simulation_specs({"duration": 1.0, "gains": GAINS}, ["bsc"])
    defaults = ScenarioSpec.parse({"duration": 1.0, "controller": "bsc"}).normalised()["gains"]
    assert spec.normalised()["gains"] == {**defaults, **GAINS} != defaults


def test_a_scenarios_own_gains_stay_with_its_controller_and_the_others_take_their_defaults():
    specs = simulation_specs({"duration": 1.0, "controller": "bsc", "gains": GAINS}, ["bsc", "bsc_pid"])
    assert {k: specs[0].normalised()["gains"][k] for k in GAINS} == GAINS
    assert specs[1].normalised()["gains"] == ScenarioSpec.parse({"controller": "bsc_pid"}).normalised()["gains"]


@pytest.mark.parametrize("scenario, message", [
    ({"duration": 1.0, "gains": GAINS}, "names no controller"),
    ({"duration": 1.0, "controller": "bsc", "gains": GAINS}, "scenario.controller 'bsc', which is not among"),
], ids=["no controller", "another controller"])
def test_gains_that_belong_to_no_simulated_controller_are_refused(scenario, message):
    with pytest.raises(SpecValidationError) as raised:
        simulation_specs(scenario, ["bsc_pid", "bsc_npid"])
    (error,) = raised.value.errors
    assert error["field"] == "scenario.gains" and error["value"] == GAINS and message in error["message"]


def test_gains_given_per_controller_leave_nothing_unassigned():
    specs = simulation_specs({"duration": 1.0, "gains": GAINS}, ["bsc"], gains={"bsc": {"kx": 1.5}})
    assert specs[0].normalised()["gains"]["kx"] == 1.5
