"""`wmrlab presets` and `preset:NAME` wherever a command takes a scenario, tuning or campaign file."""

from __future__ import annotations

import json
import tomllib

import pytest

import wmrlab
from tests.cli_runner import cli_runner

from wmrlab.cli.main import app
from wmrlab.errors import SpecError
from wmrlab.paths import experiments_dir
from wmrlab.scenario import load_document
from wmrlab.scenario.presets import portable_text, preset_path, presets


def test_every_shipped_file_but_the_table_list_is_a_preset_of_its_kind():
    found = {p.name: p.kind for p in presets()}
    files = {p.relative_to(experiments_dir()).with_suffix("").as_posix()
             for p in experiments_dir().rglob("*.toml")
             if "plugins" not in p.relative_to(experiments_dir()).parts}  # plug-in packages' own metadata
    assert {name for name, kind in found.items() if kind != "result"} == files - {"thesis/tables"}
    assert {name for name, kind in found.items() if kind == "result"} == {
        p.relative_to(experiments_dir()).with_suffix("").as_posix() for p in experiments_dir().rglob("*.json")
        if "plugins" not in p.relative_to(experiments_dir()).parts}  # tuning results (`wmrlab tune --out`)
    assert found["thesis/eight-origin-bsc_npid"] == "scenario"
    assert found["tuning/bsc_npid"] == "tuning" and found["tuning/bsc_npid-robust-linear"] == "tuning"
    assert {k for k, v in found.items() if v == "campaign"} == {
        f"campaigns/{p.stem}" for p in (experiments_dir() / "campaigns").glob("*.toml")}
    assert {k for k, v in found.items() if v == "benchmark"} == {
        f"benchmarks/{p.stem}" for p in (experiments_dir() / "benchmarks").glob("*.toml")}


def test_unknown_names_are_refused_with_close_matches():
    with pytest.raises(SpecError, match="did you mean thesis/eight-origin-bsc_npid"):
        preset_path("thesis/eight-origin-bsc-npid")
    with pytest.raises(SpecError, match="preset"):
        preset_path("../pyproject")


def test_simulate_takes_a_preset_as_it_takes_the_file():
    by_name = cli_runner().invoke(app, ["simulate", "preset:thesis/linear-origin-bsc", "--json"])
    by_file = cli_runner().invoke(app, ["simulate", str(experiments_dir() / "thesis/linear-origin-bsc.toml"),
                                       "--json"])
    assert by_name.exit_code == 0, by_name.output
    assert json.loads(by_name.stdout) == json.loads(by_file.stdout)


def test_list_show_and_copy(tmp_path):
    listed = cli_runner().invoke(app, ["presets", "list", "--kind", "tuning", "--json"])
    assert listed.exit_code == 0, listed.output
    assert {p["name"] for p in json.loads(listed.stdout)} == {
        f"tuning/{p.relative_to(experiments_dir() / 'tuning').with_suffix('').as_posix()}"
        for p in (experiments_dir() / "tuning").rglob("*.toml")}
    shown = cli_runner().invoke(app, ["presets", "show", "campaigns/disturbance-linear"])
    assert shown.stdout == (experiments_dir() / "campaigns/disturbance-linear.toml").read_text()
    copied = cli_runner().invoke(app, ["presets", "copy", "tuning/bsc_npid-robust-linear", str(tmp_path)])
    assert copied.exit_code == 0, copied.output
    target = tmp_path / "bsc_npid-robust-linear.toml"
    again = cli_runner().invoke(app, ["presets", "copy", "tuning/bsc_npid-robust-linear", str(tmp_path)])
    assert again.exit_code != 0 and "--force" in str(again.exception)
    # The copy's scenario references are presets now, and read the same scenarios as the original's.
    copy = tomllib.loads(target.read_text())
    assert [s["scenario"] for s in copy["scenarios"]] == [
        "preset:thesis/linear-origin-bsc_npid", "preset:thesis/linear-p2_1_90-bsc_npid",
        "preset:thesis/linear-p3_0_120-bsc_npid"]
    original = preset_path("tuning/bsc_npid-robust-linear")
    assert portable_text(original) == target.read_text()
    from wmrlab.tuning import TuningSpec

    assert (TuningSpec.parse(load_document(target), base_dir=target.parent).normalised()
            == TuningSpec.parse(load_document(original), base_dir=original.parent).normalised())


def test_a_copied_campaign_still_finds_the_tuning_results_it_names(tmp_path):
    from wmrlab.campaigns import CampaignSpec

    copied = cli_runner().invoke(app, ["presets", "copy", "campaigns/sample-rate-linear", str(tmp_path)])
    assert copied.exit_code == 0, copied.output
    target = tmp_path / "sample-rate-linear.toml"
    tunings = [entry.get("tuning") for entry in tomllib.loads(target.read_text())["controllers"]]
    assert "preset:campaigns/sample-rate-gains/bsc_npid" in tunings
    original = preset_path("campaigns/sample-rate-linear")
    copy = CampaignSpec.parse(load_document(target), base_dir=target.parent)
    assert copy.model_dump() == CampaignSpec.parse(load_document(original), base_dir=original.parent).model_dump()


def test_a_tuning_result_is_listed_as_a_result_and_is_not_a_scenario():
    listed = cli_runner().invoke(app, ["presets", "list", "--kind", "result", "--json"])
    assert listed.exit_code == 0, listed.output
    assert "campaigns/sample-rate-gains/bsc" in {p["name"] for p in json.loads(listed.stdout)}
    with pytest.raises(SpecError, match="tuning's result"):
        wmrlab.preset("campaigns/sample-rate-gains/bsc")
