"""`wmrlab bound SCENARIO` and the bound beside a tuning under limits."""

from __future__ import annotations

import json

from tests.cli_runner import cli_runner

from wmrlab.cli.main import app

LIMITED = """
controller = "bsc"
duration = 10.0
robot = "thesis"

[trajectory]
type = "linear"

[actuator]
type = "dc_motor"

[control]
rate = 50.0
"""


def test_bound_prints_the_figure_and_its_json(tmp_path):
    path = tmp_path / "limited.toml"
    path.write_text(LIMITED)
    text = cli_runner().invoke(app, ["bound", str(path)])
    data = json.loads(cli_runner().invoke(app, ["bound", "--json", str(path)]).stdout)
    assert text.exit_code == 0 and text.stdout.startswith("bound ≥ 0.304 m\n")
    assert "A* = 2.525 m/s²" in text.stdout
    assert abs(data["rms_epose"] - 0.305) < 0.003 and data["torque_limit"] == 20.45 and data["reason"] == ""


def test_bound_says_why_there_is_none(tmp_path):
    path = tmp_path / "free.toml"
    path.write_text('controller = "bsc"\nduration = 1.0\n')
    result = cli_runner().invoke(app, ["bound", str(path)])
    assert result.exit_code == 0 and "no physical bound: the wheel torque is not limited" in result.stdout


def test_tune_shows_the_bound_beside_the_tuned_gains(tmp_path):
    path = tmp_path / "tune.toml"
    path.write_text('controller = "bsc"\nobjective = "rms_epose"\npopulation = 4\ngenerations = 1\nseed = 2\n'
                    + LIMITED.replace('controller = "bsc"\n', "").replace("\n[", "\n[scenario.")
                    .replace("duration", "[scenario]\nduration"))
    result = cli_runner().invoke(app, ["tune", "-q", str(path)])
    data = json.loads(cli_runner().invoke(app, ["tune", "-q", "--json", str(path)]).stdout)
    assert result.exit_code == 0, result.stdout
    line = next(x for x in result.stdout.splitlines() if x.startswith("physical bound ≥ 0.304 m"))
    ratio = float(line.rsplit(" are ", 1)[1].split("×")[0])
    assert ratio >= 1.0
    assert abs(ratio - data["metrics"]["rms_epose"] / 0.30434) < 0.01
