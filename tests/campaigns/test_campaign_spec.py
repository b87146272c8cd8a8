"""Campaign specs: what is accepted, what is refused with a message naming field, value and what is allowed."""

from __future__ import annotations

import json
import math

import pytest

from wmrlab.campaigns import CampaignSpec, load_campaign
from wmrlab.campaigns.spec import MAX_WORK
from wmrlab.core.gains import thesis_gains
from wmrlab.paths import experiments_dir
from wmrlab.scenario import SpecValidationError

SWEEP = {"base": {"duration": 1.0}, "vary": {"disturbance": {"amplitude": {"linspace": [0, 12, 5]}}}}


def _errors(data: dict, **kwargs) -> dict[str, dict]:
    with pytest.raises(SpecValidationError) as info:
        CampaignSpec.parse(data, **kwargs)
    return {e["field"]: e for e in info.value.errors}


def test_defaults_compare_the_three_controllers_with_the_thesis_gains():
    spec = CampaignSpec.parse(SWEEP)
    assert [c.label for c in spec.controllers] == ["BSC", "BSC+PID", "BSC+NPID"]
    assert spec.controllers[2].gains["kx"] == thesis_gains("bsc_npid").kx
    assert spec.sample_count == 5 and spec.evaluations == 15
    assert spec.work() == 15 * (1000 + 1)


def test_the_normalised_spec_parses_to_itself_and_the_name_does_not_change_the_hash():
    spec = CampaignSpec.parse({**SWEEP, "name": "a", "seed": 4, "samples": 3,
                               "vary": {**SWEEP["vary"], "plant": {"mass": {"within_percent": 10}}}})
    again = CampaignSpec.parse(json.loads(json.dumps(spec.normalised())))
    assert again.normalised() == spec.normalised()
    assert CampaignSpec.parse({**spec.normalised(), "name": "b"}).content_hash() == spec.content_hash()
    assert CampaignSpec.parse({**spec.normalised(), "seed": 5}).content_hash() != spec.content_hash()


def test_an_axis_takes_exactly_one_form():
    errors = _errors({**SWEEP, "vary": {"plant": {"mass": {"values": [100.0], "uniform": [90.0, 110.0]}}}})
    assert "vary.plant.mass" in errors
    assert "exactly one of" in errors["vary.plant.mass"]["message"]


@pytest.mark.parametrize("axis, field, text", [
    ({"linspace": [0, 1, 2.5]}, "vary.disturbance.amplitude.linspace", "whole number"),
    ({"linspace": [0, 1]}, "vary.disturbance.amplitude.linspace", "[start, stop, count]"),
    ({"uniform": [3.0, 1.0]}, "vary.disturbance.amplitude.uniform", "low < high"),
    ({"values": ["4"]}, "vary.disturbance.amplitude.values.0", "number"),
    ({"normal": {"mean": 1.0, "std": -1.0}}, "vary.disturbance.amplitude.normal.std", "greater than 0"),
])
def test_malformed_axes_name_their_field(axis, field, text):
    errors = _errors({**SWEEP, "vary": {"disturbance": {"amplitude": axis}}})
    assert field in errors, errors
    assert text in errors[field]["message"]


def test_values_outside_what_a_scenario_accepts_are_refused():
    errors = _errors({**SWEEP, "vary": {"plant": {"mass": {"uniform": [-5.0, 130.0]}}}})
    assert errors["vary.plant.mass.uniform"]["value"] == [-5.0, 130.0]
    assert "0 < plant.mass" in errors["vary.plant.mass.uniform"]["message"]
    errors = _errors({**SWEEP, "vary": {"plant": {"wheel_radius": {"percent": [-100.0, 0.0]}}}})
    assert "exceed -100" in errors["vary.plant.wheel_radius.percent"]["message"]


def test_a_percentage_needs_a_base_value():
    errors = _errors({**SWEEP, "vary": {"plant": {"torque_limit": {"within_percent": 10}}}})
    assert "no value to take a percentage of" in errors["vary.plant.torque_limit.within_percent"]["message"]


def test_every_sampled_plant_keeps_a_positive_inertia_about_the_axle():
    # I − m d² > 0 (Appendix A1): 15 > 150 · 0.35² = 18.4 fails at the corner of the box
    errors = _errors({**SWEEP, "vary": {"plant": {"mass": {"uniform": [100.0, 150.0]},
                                                  "com_offset": {"values": [0.1, 0.35]}}}})
    assert "I − m_t d²" in errors["vary.plant.inertia"]["message"]


def test_several_samples_need_a_random_quantity_and_a_band_needs_a_sweep():
    assert "random quantity" in _errors({**SWEEP, "samples": 10})["samples"]["message"]
    grid = {"disturbance": {"amplitude": {"values": [0.0, 1.0]}, "frequency": {"values": [1.0, 2.0]}}}
    assert "1-D sweep" in _errors({**SWEEP, "vary": grid, "band": {"relative": 1.1}})["band"]["message"]
    assert "exactly one of" in _errors({**SWEEP, "band": {"relative": 1.1, "max": 0.1}})["band"]["message"]


def test_the_work_budget_names_its_numbers():
    errors = _errors({"base": {"duration": 2000.0, "dt": 0.001},
                      "vary": {"disturbance": {"amplitude": {"linspace": [0, 1, 1000]}}}})
    assert f"{MAX_WORK:,}" in errors["samples"]["message"]


def test_controller_entries_take_own_gains_and_unique_labels():
    spec = CampaignSpec.parse({**SWEEP, "controllers": [{"controller": "bsc"},
                                                        {"controller": "bsc", "gains": {"kx": 5.0}}]})
    assert [c.label for c in spec.controllers] == ["BSC", "BSC (own gains)"]
    assert spec.controllers[1].gains == {**spec.controllers[0].gains, "kx": 5.0}
    errors = _errors({**SWEEP, "controllers": [{"controller": "bsc", "label": "x"},
                                               {"controller": "bsc_pid", "label": "x"}]})
    assert "unique" in errors["controllers.1.label"]["message"]
    errors = _errors({**SWEEP, "controllers": [{"controller": "bsc", "gains": {"kp1": 1.0}}]})
    assert "unknown gain" in errors["controllers.0.gains.kp1"]["message"]
    assert "controllers.0.controller" in _errors({**SWEEP, "controllers": [{"controller": "lqr"}]})


def test_a_tuning_result_file_supplies_the_gains(tmp_path):
    tuned = {"controller": "bsc_npid", "best_gains": {**vars(thesis_gains("bsc_npid")), "kx": 40.0}}
    (tmp_path / "tuned.json").write_text(json.dumps(tuned))
    spec = CampaignSpec.parse({**SWEEP, "controllers": [{"controller": "bsc_npid", "tuning": "tuned.json"}]},
                              base_dir=tmp_path)
    assert spec.controllers[0].gains["kx"] == 40.0 and spec.controllers[0].label == "BSC+NPID (tuned)"
    wrong = _errors({**SWEEP, "controllers": [{"controller": "bsc", "tuning": "tuned.json"}]}, base_dir=tmp_path)
    assert "tunes bsc_npid, not bsc" in wrong["controllers.0.tuning"]["message"]
    missing = _errors({**SWEEP, "controllers": [{"controller": "bsc", "tuning": "nope.json"}]}, base_dir=tmp_path)
    assert missing["controllers.0.tuning"]["message"] == "no such file"


def test_a_stored_tuning_is_resolved_by_the_caller():
    entry = {"controller": "bsc", "tuning": 12}
    assert "resolved by the service" in _errors({**SWEEP, "controllers": [entry]})["controllers.0.tuning"]["message"]
    spec = CampaignSpec.parse({**SWEEP, "controllers": [entry]}, tunings=lambda i: ("bsc", {"k1": 50.0 + i}))
    assert spec.controllers[0].gains["k1"] == 62.0 and spec.controllers[0].label == "BSC (tuning 12)"


def test_the_base_scenario_may_be_a_file_relative_to_the_spec(tmp_path):
    (tmp_path / "base.toml").write_text('controller = "bsc_pid"\nduration = 2.0\n[gains]\nkp1 = 50.0\n')
    (tmp_path / "c.toml").write_text('base = "base.toml"\n[[controllers]]\ncontroller = "bsc_pid"\n'
                                     '[vary.initial_pose.x]\nvalues = [0.0, 1.0]\n')
    spec = load_campaign(tmp_path / "c.toml")
    assert spec.base.duration == 2.0 and spec.controllers[0].gains["kp1"] == 50.0  # its own controller's gains
    errors = _errors({**SWEEP, "base": "base.toml"})
    assert "not accepted here" in errors["base"]["message"]
    errors = _errors({**SWEEP, "base": {"duration": -1.0}})
    assert "base.duration" in errors


def test_robust_tuning_settings_are_validated_against_the_campaign():
    vary = {"plant": {"mass": {"within_percent": 10}}}
    base = {"base": {"duration": 1.0}, "vary": vary, "samples": 10, "seed": 1}
    spec = CampaignSpec.parse({**base, "tuning": {"controller": "bsc_npid", "samples": 4, "population": 4,
                                                  "generations": 2}})
    assert spec.tuning.target == "BSC+NPID" and spec.tuning.spec.controller == "bsc_npid"
    assert CampaignSpec.parse(spec.normalised()).tuning.normalised() == spec.tuning.normalised()
    errors = _errors({**base, "tuning": {"controller": "lqr"}})
    assert "allowed: BSC, BSC+PID, BSC+NPID" in errors["tuning.controller"]["message"]
    errors = _errors({**base, "tuning": {"controller": "bsc", "population": 1, "statistic": "median"}})
    assert "tuning.statistic" in errors
    errors = _errors({**base, "tuning": {"controller": "bsc", "population": 1}})
    assert "tuning.population" in errors


@pytest.mark.parametrize("name", ["disturbance-linear", "disturbance-eight", "monte-carlo-linear", "torque-limit-linear",
                                  "disturbance-grid-linear", "robust-npid-linear"])
def test_the_presets_parse(name):
    spec = load_campaign(experiments_dir() / "campaigns" / f"{name}.toml")
    assert spec.evaluations > 0


def test_the_disturbance_presets_sweep_0_to_12_nm_at_2_rad_s_from_the_origin():
    for name, duration in (("disturbance-linear", 10.0), ("disturbance-eight", 20 * math.pi)):
        spec = load_campaign(experiments_dir() / "campaigns" / f"{name}.toml")
        assert [c.controller for c in spec.controllers] == ["bsc", "bsc_pid", "bsc_npid"]
        assert spec.base.disturbance.frequency == 2.0 and spec.base.initial_pose == (0.0, 0.0, 0.0)
        assert spec.base.duration == pytest.approx(duration)
        assert spec.vary.axes()["disturbance.amplitude"].grid_values(None).tolist() == [0.5 * i for i in range(25)]
    mc = load_campaign(experiments_dir() / "campaigns" / "monte-carlo-linear.toml")
    assert mc.sample_count == 1000 and mc.base.duration == 10.0 and mc.seed is not None
