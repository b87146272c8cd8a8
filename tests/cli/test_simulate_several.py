"""`wmrlab simulate A.toml B.toml …` and `wmrlab simulate 'runs/*.toml'`: several scenarios in one process, each
result labelled by its file and equal to that file simulated alone; every file checked before the first runs."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from tests.cli_runner import cli_runner

from wmrlab.cli.main import app, main
from wmrlab.core import simulate
from wmrlab.scenario import load_scenario

SCENARIOS = {
    "eight.toml": 'controller = "bsc_npid"\nname = "short eight"\nduration = 1.0\n'
                  '[trajectory]\ntype = "eight"\n',
    "line.toml": 'controller = "bsc"\nduration = 1.5\ninitial_pose = [0.5, -0.5, 0.0]\n'
                 '[trajectory]\ntype = "linear"\n',
    "circle.toml": 'controller = "bsc_pid"\nname = "short circle"\nduration = 1.0\n'
                   '[trajectory]\ntype = "circle"\n',
}


@pytest.fixture
def runs(tmp_path) -> Path:
    folder = tmp_path / "runs"
    folder.mkdir()
    for name, text in SCENARIOS.items():
        (folder / name).write_text(text)
    return folder


def _alone(path: Path):
    return simulate(load_scenario(path).to_setup())


@pytest.fixture
def failing(monkeypatch, capsys):
    """Run `wmrlab ARGS…` as the console script does, expecting it to exit: (status, stdout, stderr)."""
    def run(*args: str) -> tuple[int, str, str]:
        monkeypatch.setattr(sys, "argv", ["wmrlab", *args])
        with pytest.raises(SystemExit) as info:
            main()
        captured = capsys.readouterr()
        return info.value.code, captured.out, captured.err
    return run


def test_several_files_print_one_labelled_table_each(runs):
    files = [str(runs / "line.toml"), str(runs / "eight.toml")]
    result = cli_runner().invoke(app, ["simulate", *files])
    assert result.exit_code == 0, result.output
    blocks = result.output.strip().split("\n\n")
    assert len(blocks) == 2
    for block, file in zip(blocks, files):
        lines = block.splitlines()
        title = load_scenario(file).name or "BSC on linear"
        assert lines[0] == f"{file}: {title}"
        row = next(line for line in lines if line.startswith("rms_epose"))
        assert row.split()[1:] == ["m", f"{_alone(Path(file)).metrics.rms_epose:.4f}"]


def test_a_glob_runs_its_matches_in_order_and_json_names_each_file(runs):
    result = cli_runner().invoke(app, ["simulate", str(runs / "*.toml"), "--json"])
    assert result.exit_code == 0, result.output
    documents = json.loads(result.output)
    assert [d["file"] for d in documents] == sorted(str(p) for p in runs.glob("*.toml"))
    for document in documents:
        spec = load_scenario(document["file"])
        assert document["scenario"] == spec.normalised()
        assert document["metrics"] == _alone(Path(document["file"])).metrics.as_dict()


def test_one_file_keeps_the_single_document(runs):
    result = cli_runner().invoke(app, ["simulate", str(runs / "eight.toml"), "--json"])
    assert result.exit_code == 0, result.output
    assert json.loads(result.output).keys() == {"scenario", "metrics", "verdicts"}


def test_a_bad_file_is_named_and_nothing_runs_before_it_is_reported(runs, failing):
    (runs / "zz_bad.toml").write_text('controller = "bsc"\nspeed = 3\n')
    code, out, err = failing("simulate", str(runs / "eight.toml"), str(runs / "zz_bad.toml"))
    assert code == 2 and out == ""  # the good file did not run first
    assert err == f"error: {runs / 'zz_bad.toml'}: speed: got 3; unknown field\n"


def test_json_errors_keep_the_field_and_name_the_file(runs, failing):
    (runs / "zz_bad.toml").write_text('controller = "bsc"\nspeed = 3\n')
    code, _, err = failing("simulate", str(runs / "*.toml"), "--json")
    error = json.loads(err)["error"]
    assert code == 2 and error["kind"] == "usage"
    assert error["message"].startswith(f"{runs / 'zz_bad.toml'}: ")
    assert error["errors"] == [{"field": "speed", "value": 3, "message": "unknown field"}]


@pytest.mark.parametrize("argument, message", [
    ("nothing-*.toml", "nothing-*.toml: no file matches this pattern"),
    ("missing.toml", "missing.toml: no such file"),
])
def test_an_argument_naming_no_file_is_one_error_line(runs, failing, argument, message):
    code, out, err = failing("simulate", str(runs / "eight.toml"), argument)
    assert code == 2 and out == ""
    assert err == f"error: {message}\n"


def test_several_series_files_are_named_by_each_scenario(runs, tmp_path):
    pattern = tmp_path / "series" / "{stem}.csv"
    pattern.parent.mkdir()
    files = [str(runs / "eight.toml"), str(runs / "line.toml")]
    result = cli_runner().invoke(app, ["simulate", *files, "-o", str(pattern)])
    assert result.exit_code == 0, result.output
    for stem in ("eight", "line"):
        table = np.loadtxt(tmp_path / "series" / f"{stem}.csv", delimiter=",", skiprows=1)
        np.testing.assert_allclose(table, _alone(runs / f"{stem}.toml").series, rtol=1e-9, atol=1e-12)


def test_several_scenarios_need_stem_in_the_output_path(runs, tmp_path, failing):
    code, out, err = failing("simulate", str(runs / "*.toml"), "-o", str(tmp_path / "x.csv"))
    assert code == 2 and out == ""
    assert err.startswith(f"error: --output: got '{tmp_path / 'x.csv'}'") and "must hold {stem}" in err
    assert not (tmp_path / "x.csv").exists()


def test_the_console_script_runs_several_scenarios_in_one_process(runs):
    command = Path(sys.executable).parent / "wmrlab"
    done = subprocess.run([str(command), "simulate", str(runs / "*.toml"), "--json"], capture_output=True,
                          text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    documents = json.loads(done.stdout)
    assert len(documents) == 3
    for document in documents:
        assert document["metrics"] == _alone(Path(document["file"])).metrics.as_dict()
