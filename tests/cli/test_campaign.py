"""`wmrlab campaign` and `wmrlab export campaign` through the command line."""

from __future__ import annotations

import csv
import io
import json

import pytest
from tests.cli_process import run_each
from tests.cli_runner import cli_runner

from tests.reports.latex_compile import compile_latex
from wmrlab.campaigns import CampaignSpec, run_campaign
from wmrlab.cli.main import app
from wmrlab.db import Database
from wmrlab.db.migrate import upgrade
from wmrlab.db.repositories import JobStore, RunStore, TuningStore
from wmrlab.db.repositories.campaigns import CampaignStore
from wmrlab.jobs.campaign_submission import campaign_payload, campaign_spec, submit_campaign
from wmrlab.jobs.execution import Invocation, execute
from wmrlab.jobs.submission import Labels

SPEC = """
name = "short sweep"
samples = 3
seed = 5

[base]
duration = 0.8

[vary.disturbance.amplitude]
linspace = [0.0, 12.0, 3]

[vary.plant.mass]
within_percent = 10

[band]
relative = 1.01
"""


@pytest.fixture
def spec_file(tmp_path):
    path = tmp_path / "campaign.toml"
    path.write_text(SPEC)
    return path


def _spec() -> CampaignSpec:
    import tomllib

    return CampaignSpec.parse(tomllib.loads(SPEC))


def test_json_is_the_summary_of_the_campaign_run_directly(spec_file):
    result = cli_runner().invoke(app, ["campaign", str(spec_file), "--json"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    direct = run_campaign(_spec())
    assert data["summary"] == json.loads(json.dumps(direct.summary()))
    assert data["seed"] == 5 and data["evaluations"] == 27 and "samples" not in data
    assert [c["label"] for c in data["controllers"]] == ["BSC", "BSC+PID", "BSC+NPID"]
    # a progress line per update on stderr when it is not a terminal; the last one complete
    assert result.stderr.splitlines()[-1].startswith("[" + "#" * 24 + "] 27/27 simulations")


def test_json_with_samples_and_another_metric(spec_file):
    result = cli_runner().invoke(app, ["campaign", str(spec_file), "--json", "--samples", "-m", "itae", "-q"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["summary"]["metric"] == "itae" and len(data["samples"]) == 27 and result.stderr == ""
    direct = run_campaign(_spec())
    assert data["samples"][4]["metrics"]["itae"] == direct.arrays.sample_metrics(1, 1)["itae"]


def test_text_shows_statistics_band_and_worst_cases(spec_file):
    result = cli_runner().invoke(app, ["campaign", str(spec_file), "-q"])
    assert result.exit_code == 0, result.output
    summary = run_campaign(_spec()).summary()
    for text in ("short sweep", "9 samples × 3 controllers = 27 simulations", "(seed 5)", "band: mean rms_epose",
                 "worst case per controller", "BSC+NPID", "amplitude 12"):
        assert text in result.stdout, text
    for crossing in summary["band"]["controllers"]:
        line = next(ln for ln in result.stdout.splitlines() if ln.startswith(crossing["label"] + " ") and "N·m" in ln)
        expected = "inside throughout" if crossing["leaves_at"] is None else f"{crossing['leaves_at']:g} N·m"
        assert expected in line


def test_the_seed_option_draws_other_samples(spec_file):
    one = json.loads(cli_runner().invoke(app, ["campaign", str(spec_file), "--json", "-q", "--seed", "6"]).stdout)
    assert one["seed"] == 6
    assert one["summary"] == json.loads(json.dumps(run_campaign(_spec().with_seed(6)).summary()))


def test_a_result_file_exports_like_the_campaign(spec_file, tmp_path):
    out = tmp_path / "result.json"
    assert cli_runner().invoke(app, ["campaign", str(spec_file), "-q", "--out", str(out)]).exit_code == 0
    summary = run_campaign(_spec()).summary()
    result = cli_runner().invoke(app, ["export", "campaign", "--file", str(out), "-p", "6"])
    assert result.exit_code == 0, result.output
    rows = list(csv.DictReader(io.StringIO(result.stdout)))
    assert float(rows[2]["median e_pose (m)"]) == pytest.approx(
        summary["controllers"][2]["statistics"]["rms_epose"]["p50"], abs=5e-7)
    samples = cli_runner().invoke(app, ["export", "campaign", "--file", str(out), "-t", "samples"]).stdout
    assert len(list(csv.DictReader(io.StringIO(samples)))) == 27
    itae = cli_runner().invoke(app, ["export", "campaign", "--file", str(out), "-m", "itae", "-p", "6"]).stdout
    assert float(next(csv.DictReader(io.StringIO(itae)))["mean ITAE"]) == pytest.approx(
        run_campaign(_spec()).summary("itae")["controllers"][0]["statistics"]["itae"]["mean"], abs=5e-7)


def test_a_stored_campaign_exports_to_csv_and_latex_that_compiles(tmp_path):
    url = f"sqlite:///{tmp_path / 'wmrlab.sqlite'}"
    db = Database(url)
    upgrade(db)
    spec = campaign_spec({**_spec().normalised(), "name": "stored"},
                         TuningStore(db))
    job, campaign_id, _ = submit_campaign(JobStore(db), RunStore(db), CampaignStore(db), spec,
                                          campaign_payload(spec, Labels()), max_attempts=1)
    (claimed,) = JobStore(db).claim("tests", limit=1, lease_seconds=600)
    assert execute(Invocation("campaign", claimed.lease, claimed.job.payload, url)) == "succeeded"
    db.dispose()
    csv_text = cli_runner().invoke(app, ["export", "campaign", str(campaign_id), "--db", url, "-t", "band"]).stdout
    band = list(csv.DictReader(io.StringIO(csv_text)))
    assert [r["controller"] for r in band] == ["BSC", "BSC+PID", "BSC+NPID"]
    latex = tmp_path / "points.tex"
    result = cli_runner().invoke(app, ["export", "campaign", str(campaign_id), "--db", url, "-t", "points",
                                      "-o", str(latex)])
    assert result.exit_code == 0, result.output
    compile_latex(latex.read_text(), tmp_path)


def test_errors_are_one_line_with_exit_2(spec_file, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text(SPEC.replace("within_percent = 10", "within_percent = 150"))
    too_wide, no_tuning, missing, unnamed = run_each(
        ["campaign", str(bad)], ["campaign", str(spec_file), "--tune"],
        ["export", "campaign", "--file", str(tmp_path / "missing.json")], ["export", "campaign"])
    assert too_wide.returncode == 2 and too_wide.stderr.count("\n") == 1
    assert too_wide.stderr.startswith("error: vary.plant.mass.within_percent: got 150")
    assert no_tuning.returncode == 2 and "no [tuning] table" in no_tuning.stderr
    assert missing.returncode == 2 and "no such file" in missing.stderr
    assert unnamed.returncode == 2 and "name a stored campaign" in unnamed.stderr


def test_tune_adds_the_robustly_tuned_controller(tmp_path):
    path = tmp_path / "robust.toml"
    path.write_text(SPEC + '\n[[controllers]]\ncontroller = "bsc"\n\n[tuning]\ncontroller = "bsc"\n'
                    'statistic = "worst"\nsamples = 3\npopulation = 4\ngenerations = 2\nseed = 1\n')
    result = cli_runner().invoke(app, ["campaign", str(path), "--tune", "--json"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert [c["label"] for c in data["controllers"]] == ["BSC", "BSC (robust worst)"]
    assert data["controllers"][1]["gains"] == data["tuning"]["best_gains"]
    assert len(data["tuning"]["history"]) == 3 and "robust tuning generation 2/2" in result.stderr


def test_a_machine_campaign_summarises_a_realism_metric(tmp_path):
    path = tmp_path / "machine.json"
    path.write_text(json.dumps({
        "base": {"duration": 0.5, "robot": "thesis", "actuator": {"type": "dc_motor"}, "control": {"rate": 100.0},
                 "trajectory": {"type": "linear", "vx": 0.3, "vy": 0.4}},
        "controllers": [{"controller": "bsc"}], "vary": {"control": {"rate": {"values": [50.0, 100.0]}}}}))
    result = cli_runner().invoke(app, ["campaign", str(path), "-q", "-m", "electrical_energy"])
    assert result.exit_code == 0, result.output
    assert "electrical_energy (runs that did not diverge)" in result.stdout
    bad = cli_runner().invoke(app, ["campaign", str(path), "-q", "-m", "amps"])
    assert bad.exit_code != 0 and "voltage_limit_time" in str(bad.exception)
