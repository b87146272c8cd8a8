"""The sample-rate campaign preset: the thesis's gains and gains re-tuned for a sampled controller, the latter
read from files that the tuning specs beside them reproduce."""

from __future__ import annotations

import json

import pytest

from wmrlab.campaigns import load_campaign
from wmrlab.core import simulate
from wmrlab.core.gains import gains_dict, thesis_gains
from wmrlab.paths import experiments_dir
from wmrlab.scenario import ScenarioSpec, load_document
from wmrlab.tuning import TuningSpec

PRESET = experiments_dir() / "campaigns" / "sample-rate-linear.toml"
GAINS = experiments_dir() / "campaigns" / "sample-rate-gains"
TUNING = experiments_dir() / "tuning" / "sample-rate"
CONTROLLERS = ("bsc", "bsc_pid", "bsc_npid")


def _result(controller: str) -> dict:
    return json.loads((GAINS / f"{controller}.json").read_text(encoding="utf-8"))


def test_the_preset_compares_thesis_and_retuned_gains_of_every_controller():
    spec = load_campaign(PRESET)
    entries = {(c.controller, c.label): c for c in spec.controllers}
    assert len(spec.controllers) == 2 * len(CONTROLLERS)
    for controller in CONTROLLERS:
        thesis, tuned = (c for c in spec.controllers if c.controller == controller)
        assert thesis.gains == gains_dict(thesis_gains(controller))
        assert tuned.gains == _result(controller)["best_gains"] != thesis.gains
    assert len(entries) == len(spec.controllers)
    rates = spec.vary.axes()["control.rate"].values
    assert min(rates) == 10.0 and max(rates) == 1000.0


@pytest.mark.parametrize("controller", CONTROLLERS)
def test_each_gains_file_is_the_result_of_its_tuning_spec(controller):
    result = _result(controller)
    spec = TuningSpec.parse(load_document(TUNING / f"{controller}.toml"), base_dir=TUNING)
    assert result["spec"] == spec.normalised()
    assert f"wmrlab tune experiments/tuning/sample-rate/{controller}.toml" in result["comment"]
    assert spec.population * spec.generations == 900  # the thesis's GA budget (Table 4.1)
    base = load_campaign(PRESET).base.normalised()
    (scenario,) = result["spec"]["scenarios"]
    sampled = ScenarioSpec.parse({**scenario["scenario"], "gains": result["best_gains"]})
    assert sampled.normalised()["control"]["rate"] == 50.0
    tuned_on = sampled.normalised()
    for key in set(base) - {"controller", "name", "gains"}:  # the campaign's scenario, sampled at 50 Hz
        assert tuned_on[key] == base[key], key
    assert set(tuned_on) - set(base) == {"control"}
    # The stored objective is what the gains give on that scenario; the thesis's gains diverge there.
    metrics = simulate(sampled.to_setup()).metrics
    assert metrics.rms_epose == pytest.approx(result["best_objective"], rel=1e-12) and not metrics.diverged
    thesis = ScenarioSpec.parse({**scenario["scenario"], "gains": gains_dict(thesis_gains(controller))})
    assert simulate(thesis.to_setup()).metrics.diverged
