"""`wmrlab tune` and `wmrlab reproduce --tune` through the command line."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest
from tests.cli_runner import cli_runner

from wmrlab.cli.main import app
from wmrlab.core import simulate
from wmrlab.core.gains import gain_names
from wmrlab.core.metrics import Metrics
from wmrlab.scenario import SpecValidationError
from wmrlab.tuning import TuningSpec
from wmrlab.tuning.runner import objective_of
from tests.reports.latex_compile import compile_latex

SPEC = """
controller = "bsc"
population = 6
generations = 3
seed = 11

[scenario]
name = "short line"
duration = 0.5
"""


@pytest.fixture
def spec_file(tmp_path):
    path = tmp_path / "tune.toml"
    path.write_text(SPEC)
    return path


def test_json_has_the_documented_shape(spec_file):
    result = cli_runner().invoke(app, ["tune", str(spec_file), "--json"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert {"best_gains", "best_objective", "history", "metrics"} <= set(data)
    assert list(data["best_gains"]) == list(gain_names("bsc"))
    assert [list(h) for h in data["history"]] == [["generation", "best", "mean", "worst"]] * 4
    assert [h["generation"] for h in data["history"]] == [0, 1, 2, 3]
    assert data["best_objective"] == data["history"][-1]["best"]
    assert set(data["metrics"]) == set(Metrics.__dataclass_fields__)
    # The metrics are those of the tuned gains on the scenario, the objective their ITAE
    spec = TuningSpec.parse({"controller": "bsc", "scenario": {"duration": 0.5}})
    tuned = simulate(spec.scenarios[0][0].with_controller("bsc", data["best_gains"]).to_setup()).metrics
    assert data["metrics"] == json.loads(json.dumps(tuned.as_dict()))
    assert data["best_objective"] == pytest.approx(objective_of(spec, data["best_gains"]), rel=1e-12)
    # progress on stderr, one line per generation when stderr is not a terminal
    assert [line.split("[")[0].strip() for line in result.stderr.splitlines()] == [
        f"generation {g}/3" for g in range(4)]


def test_several_scenarios_key_the_metrics_by_name(tmp_path):
    path = tmp_path / "robust.json"
    path.write_text(json.dumps({"controller": "bsc", "population": 4, "generations": 1, "seed": 1, "scenarios": [
        {"scenario": {"name": "a", "duration": 0.3}}, {"scenario": {"name": "b", "duration": 0.3,
                                                                   "initial_pose": [0.1, 0, 0]}, "weight": 2}]}))
    result = cli_runner().invoke(app, ["tune", str(path), "--json", "--quiet"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert set(data["metrics"]) == {"a", "b"} and result.stderr == ""
    assert [s["weight"] for s in data["scenarios"]] == [1.0, 2.0]


def test_text_output_shows_gains_objective_and_metrics(spec_file, tmp_path):
    out = tmp_path / "result.json"
    result = cli_runner().invoke(app, ["tune", str(spec_file), "--seed", "3", "--out", str(out), "-q"])
    assert result.exit_code == 0, result.output
    for text in ("kx", "k2", "with the thesis's gains", "short line", "rms_epose", "seed 3"):
        assert text in result.stdout
    saved = json.loads(out.read_text())
    assert saved["seed"] == 3 and len(saved["history"]) == 4 and "best_gains" in saved["history"][0]


def test_an_invalid_spec_names_the_field(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text(SPEC.replace("population = 6", "population = 1"))
    result = cli_runner().invoke(app, ["tune", str(path)])
    assert isinstance(result.exception, SpecValidationError)
    assert result.exception.errors[0]["field"] == "population"


def test_the_command_exits_2_with_one_error_line(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text(SPEC.replace('controller = "bsc"', 'controller = "lqr"'))
    done = subprocess.run([sys.executable, "-c", "from wmrlab.cli.main import main; main()", "tune", str(path)],
                          capture_output=True, text=True)
    assert done.returncode == 2
    assert done.stderr.startswith("error: controller: got 'lqr'") and done.stderr.count("\n") == 1


@pytest.fixture
def small_thesis_runs(monkeypatch):
    """The thesis's three GA runs shrunk to population 4, 1 generation, 0.5 s."""
    from wmrlab.thesis import tuned as thesis

    original = thesis.thesis_tuning_specs

    def small(directory=None):
        return {c: TuningSpec.parse({**s.normalised(), "population": 4, "generations": 1, "parents_mating": 2,
                                     "scenarios": [{"scenario": {**s.normalised()["scenarios"][0]["scenario"],
                                                                 "duration": 0.5}}]})
                for c, s in original(directory).items()}

    monkeypatch.setattr(thesis, "thesis_tuning_specs", small)


@pytest.mark.parametrize("fmt", ["text", "json", "markdown", "latex"])
def test_reproduce_tune_shows_tuned_beside_thesis_gains(small_thesis_runs, fmt, tmp_path):
    result = cli_runner().invoke(app, ["reproduce", "--tune", "--format", fmt])
    assert result.exit_code == 0, result.output
    if fmt == "json":
        data = json.loads(result.stdout)
        assert [t["controller"] for t in data["tuning"]] == ["bsc_npid", "bsc_pid", "bsc"]
        assert {"tuned", "thesis_gains", "thesis"} <= set(data["rows"][0])
    elif fmt == "latex":
        assert result.stdout.count(r"\begin{table}") == 4 and "BSC+NPID tuned" in result.stdout
        compile_latex(result.stdout, tmp_path)
    else:
        for text in ("BSC+NPID tuned", "e_pose thesis gains", "thesis e_pose", "5.15"):
            assert text in result.stdout
    assert "BSC+NPID" in result.stderr and "generation 1/1" in result.stderr.splitlines()[-1]
