"""`wmrlab simulate FILE [--json] [--out]`: metrics on the terminal, as JSON and the series as CSV."""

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
from wmrlab.core.simulate import CHANNELS
from wmrlab.paths import experiments_dir
from wmrlab.scenario import load_scenario

SCENARIO = """
controller = "bsc_npid"
name = "short eight"
duration = 2.0
initial_pose = [1.0, 2.0, 1.5707963267948966]

[trajectory]
type = "eight"
"""


@pytest.fixture
def scenario(tmp_path) -> Path:
    path = tmp_path / "eight.toml"
    path.write_text(SCENARIO)
    return path


def test_prints_a_metric_table(scenario):
    result = cli_runner().invoke(app, ["simulate", str(scenario)])
    assert result.exit_code == 0, result.output
    lines = result.output.splitlines()
    assert lines[0] == "short eight"
    expected = simulate(load_scenario(scenario).to_setup()).metrics
    row = next(line for line in lines if line.startswith("rms_epose"))
    assert row.split()[1:] == ["m", f"{expected.rms_epose:.4f}"]
    for name in ("itae", "settling_time", "peak_torque", "control_energy"):
        assert any(line.startswith(name) for line in lines), name


def test_json_holds_the_normalised_scenario_and_every_metric(scenario):
    result = cli_runner().invoke(app, ["simulate", str(scenario), "--json"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    expected = simulate(load_scenario(scenario).to_setup()).metrics.as_dict()
    assert data["metrics"] == expected
    assert {"rms_ex", "rms_ey", "rms_eth", "rms_epose", "itae"} <= data["metrics"].keys()
    assert data["scenario"]["controller"] == "bsc_npid" and len(data["scenario"]["gains"]) == 9


def test_out_writes_every_channel_at_every_sample(scenario, tmp_path):
    out = tmp_path / "series.csv"
    result = cli_runner().invoke(app, ["simulate", str(scenario), "--out", str(out)])
    assert result.exit_code == 0, result.output
    header = out.read_text().splitlines()[0]
    assert header.split(",") == list(CHANNELS)
    table = np.loadtxt(out, delimiter=",", skiprows=1)
    series = simulate(load_scenario(scenario).to_setup()).series
    assert table.shape == series.shape == (2001, 18)
    np.testing.assert_allclose(table, series, rtol=1e-9, atol=1e-12)


def test_diverged_run_says_so_on_stderr(tmp_path):
    path = tmp_path / "unstable.toml"
    path.write_text('controller = "bsc_npid"\ndt = 0.05\nduration = 5.0\n')
    result = cli_runner().invoke(app, ["simulate", str(path)])
    assert result.exit_code == 0
    assert "diverged at t = " in result.stderr


BAD = {
    "unknown field": ('controller = "bsc"\nspeed = 3\n', "speed: got 3; unknown field"),
    "bad gain": ('controller = "bsc"\n[gains]\nkp1 = 1.0\n', "gains.kp1: got 1.0; unknown gain for bsc"),
    "formula": ('controller = "bsc"\n[trajectory]\ntype = "formula"\nx = "__import__(\'os\')"\ny = "t"\n',
                "trajectory.x: got \"__import__('os')\"; function '__import__' is not allowed"),
    "reference not finite": ('controller = "bsc"\n[trajectory]\ntype = "formula"\nx = "sqrt(t - 1)"\n'
                             'y = "t"\n', "must be finite on [0, duration]"),
    "not toml": ("controller = \n", "not valid TOML"),
    "budget": ('controller = "bsc"\nduration = 3000.0\ndt = 0.0001\n', "exceeds the budget"),
}


@pytest.mark.parametrize("case", BAD.values(), ids=BAD.keys())
def test_bad_input_is_one_error_line_and_exit_2(tmp_path, monkeypatch, capsys, case):
    text, message = case
    path = tmp_path / "bad.toml"
    path.write_text(text)
    monkeypatch.setattr(sys, "argv", ["wmrlab", "simulate", str(path)])
    with pytest.raises(SystemExit) as info:
        main()
    assert info.value.code == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    lines = captured.err.splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), captured.err
    assert message in lines[0]


@pytest.mark.parametrize("argv, message, code", [
    (["simulate", "missing.toml"], "missing.toml: no such file", 2),  # the command line names no file
    (["simulate", "{scenario}", "--out", "/nonexistent-dir/x.csv"], "cannot be written", 1),  # a failure
    (["simulate", "{binary}"], "not UTF-8", 2),
])
def test_unusable_paths_are_one_error_line(tmp_path, monkeypatch, capsys, scenario, argv, message, code):
    binary = tmp_path / "binary.toml"
    binary.write_bytes(b"\xff\xfe\x00")
    argv = [a.format(scenario=scenario, binary=binary) for a in argv]
    monkeypatch.setattr(sys, "argv", ["wmrlab", *argv])
    with pytest.raises(SystemExit) as info:
        main()
    assert info.value.code == code
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 1 and err[0].startswith("error: ") and message in err[0]


def test_installed_command_runs_a_thesis_scenario():
    """The console script itself, in a fresh process, on a shipped scenario; and its error path."""
    command = Path(sys.executable).parent / "wmrlab"
    scenario = experiments_dir() / "thesis" / "linear-origin-bsc.toml"
    done = subprocess.run([str(command), "simulate", str(scenario), "--json"], capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 0, done.stderr
    metrics = json.loads(done.stdout)["metrics"]
    assert metrics["rms_epose"] == pytest.approx(0.0039, abs=0.0006)  # Table 5.10, BSC row
    failed = subprocess.run([str(command), "simulate", "nowhere.toml"], capture_output=True, text=True,
                            timeout=120)
    assert failed.returncode == 2
    assert failed.stderr.strip() == "error: nowhere.toml: no such file"
    assert "Traceback" not in failed.stderr


def test_help_describes_the_options():
    result = cli_runner().invoke(app, ["simulate", "--help"])
    assert result.exit_code == 0
    assert "--json" in result.output and "--out" in result.output
