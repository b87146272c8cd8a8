"""Conventions of the `wmrlab` command: --version, -h, completion, -o/--output, JSON errors, exit codes 2 and 1."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys

import numpy as np
import pytest
from scipy.io import loadmat
from tests.cli_runner import cli_runner

from wmrlab import __version__
from wmrlab.cli.main import app
from wmrlab.core import simulate
from wmrlab.core.simulate import CHANNELS
from wmrlab.scenario import load_scenario

SCENARIO = 'controller = "bsc_pid"\nname = "short linear"\nduration = 1.0\n[trajectory]\ntype = "linear"\n'


def wmrlab(*args: str) -> subprocess.CompletedProcess:
    """The command in a fresh process, as a shell runs it."""
    return subprocess.run([sys.executable, "-m", "wmrlab.cli.main", *args], capture_output=True, text=True,
                          timeout=120)


@pytest.fixture
def scenario(tmp_path):
    path = tmp_path / "linear.toml"
    path.write_text(SCENARIO)
    return path


def test_version_and_short_help():
    done = wmrlab("--version")
    assert done.returncode == 0 and done.stdout == f"wmrlab {__version__}\n"
    for args in (["-h"], ["simulate", "-h"], ["export", "tables", "-h"], ["presets", "copy", "-h"]):
        done = wmrlab(*args)
        assert done.returncode == 0 and done.stdout.startswith("Usage: wmrlab"), (args, done.stderr)


def test_shell_completion_is_offered():
    done = wmrlab("--help")
    assert "--install-completion" in done.stdout and "--show-completion" in done.stdout
    # The completion protocol itself: click answers the commands that start with "si".
    completion = subprocess.run([sys.executable, "-m", "wmrlab.cli.main"], capture_output=True, text=True,
                                timeout=120, env={**_env(), "_WMRLAB_COMPLETE": "complete_bash",
                                                  "COMP_WORDS": "wmrlab si", "COMP_CWORD": "1"})
    assert "simulate" in completion.stdout


def _env() -> dict:
    import os

    return dict(os.environ)


@pytest.mark.parametrize("command", [["tune"], ["export", "tables"], ["db", "upgrade"]])
def test_help_loads_neither_the_numerics_nor_pydantic_nor_other_commands(command):
    """A command's --help loads no numerics, no pydantic (the groups' flags are plain bool flags) and no other
    command's module."""
    probe = ("import sys; from wmrlab.cli.main import COMMANDS, GROUPS, main\n"
             "try:\n    main(sys.argv[1:])\nexcept SystemExit:\n    pass\n"
             "print(sorted(m for m in ('numba', 'scipy', 'numpy', 'sqlalchemy', 'fastapi', 'pygad', 'pydantic') "
             "if m in sys.modules))\n"
             "print(sorted(c[1] for c in COMMANDS + GROUPS if f'wmrlab.cli.{c[1]}' in sys.modules))")
    done = subprocess.run([sys.executable, "-c", probe, *command, "--help"], capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith(f"Usage: wmrlab {' '.join(command)}")
    heavy, commands = done.stdout.strip().splitlines()[-2:]
    assert heavy == "[]"
    assert commands == str([command[0]])


@pytest.mark.skipif(shutil.which("bash") is None, reason="needs bash")
def test_completion_flags_show_and_install_typers_script(tmp_path):
    """--show-completion prints typer's script for the calling shell; --install-completion writes it where
    ~/.bashrc sources it. Run from bash (not exec'd), which is the shell they detect."""
    def from_bash(flag: str) -> subprocess.CompletedProcess:
        return subprocess.run(["bash", "-c", f'"$0" -m wmrlab.cli.main {flag}; exit $?', sys.executable],
                              capture_output=True, text=True, timeout=120, env={**_env(), "HOME": str(tmp_path)})

    shown = from_bash("--show-completion")
    assert shown.returncode == 0, shown.stderr
    assert "_WMRLAB_COMPLETE=complete_bash" in shown.stdout
    installed = from_bash("--install-completion")
    assert installed.returncode == 0, installed.stderr
    script = tmp_path / ".bash_completions" / "wmrlab.sh"
    assert "_WMRLAB_COMPLETE=complete_bash" in script.read_text()
    assert f"source '{script}'" in (tmp_path / ".bashrc").read_text()


def test_usage_errors_exit_2_and_runtime_failures_exit_1(tmp_path):
    assert wmrlab("simulate", "--no-such-flag", "x.toml").returncode == 2  # click refuses the flag
    assert wmrlab("simulate").returncode == 2  # the argument is missing
    bad = tmp_path / "bad.toml"
    bad.write_text('controller = "pid"\n')
    assert wmrlab("simulate", str(bad)).returncode == 2  # a document that is wrong
    missing = tmp_path / "none.sqlite"
    done = wmrlab("db", "current", "--db", f"sqlite:///{missing}")
    assert done.returncode == 1 and done.stderr.count("\n") == 1 and "no database at" in done.stderr


def test_errors_under_json_are_one_json_object_on_stderr(tmp_path, scenario):
    bad = tmp_path / "bad.toml"
    bad.write_text('controller = "bsc"\n[gains]\nkp1 = 1.0\n')
    done = wmrlab("simulate", str(bad), "--json")
    assert done.returncode == 2 and done.stdout == ""
    error = json.loads(done.stderr)["error"]
    assert error["kind"] == "usage" and "gains.kp1" in error["message"]
    assert error["errors"][0]["field"] == "gains.kp1" and error["errors"][0]["value"] == 1.0
    done = wmrlab("simulate", "--json", "--bogus")
    assert done.returncode == 2 and json.loads(done.stderr)["error"]["kind"] == "usage"
    done = wmrlab("simulate", str(scenario), "--json", "-o", str(tmp_path / "no-such-dir" / "x.csv"))
    assert done.returncode == 1 and done.stdout == ""
    error = json.loads(done.stderr)["error"]
    assert error["kind"] == "failure" and "cannot be written" in error["message"]


def test_simulate_output_mat_holds_the_export_layout(scenario, tmp_path):
    out = tmp_path / "run.mat"
    result = cli_runner().invoke(app, ["simulate", str(scenario), "-o", str(out)])
    assert result.exit_code == 0, result.output
    mat = loadmat(out, squeeze_me=False)
    expected = simulate(load_scenario(scenario).to_setup())
    for i, channel in enumerate(CHANNELS):
        assert mat[channel].shape == (expected.series.shape[0], 1)
        np.testing.assert_array_equal(mat[channel][:, 0], expected.series[:, i])
    np.testing.assert_allclose(mat["e_pose"][:, 0], np.hypot(expected["e_x"], expected["e_y"]))
    run = mat["run"][0, 0]
    assert run["controller"][0] == "bsc_pid" and run["name"][0] == "short linear"
    assert float(run["metrics"][0, 0]["rms_epose"][0, 0]) == pytest.approx(expected.metrics.rms_epose)
    assert mat["scenario"][0, 0]["trajectory"][0, 0]["type"][0] == "linear"


def test_output_option_everywhere(scenario, tmp_path):
    """Every command that writes something takes -o/--output; simulate keeps --out as an alias."""
    for command in (["simulate"], ["tune"], ["campaign"], ["reproduce"], ["bench"], ["presets", "list"],
                    ["presets", "show"], ["export", "tables"], ["export", "timeseries"]):
        text = cli_runner().invoke(app, [*command, "--help"]).output
        assert "-o, --output" in text, command
    assert "--out" in cli_runner().invoke(app, ["simulate", "--help"]).output
    csv = tmp_path / "alias.csv"
    assert cli_runner().invoke(app, ["simulate", str(scenario), "--out", str(csv)]).exit_code == 0
    assert csv.read_text().splitlines()[0].split(",") == list(CHANNELS)
    listed = tmp_path / "presets.txt"
    assert cli_runner().invoke(app, ["presets", "list", "-o", str(listed)]).exit_code == 0
    assert "thesis/eight-origin-bsc_npid" in listed.read_text()
