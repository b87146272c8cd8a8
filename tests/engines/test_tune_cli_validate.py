"""`wmrlab tune` of a spec with [validate]: the best distinct gain sets again in MuJoCo, printed and in --json."""

from __future__ import annotations

import json

import pytest

from tests.cli_runner import cli_runner
from wmrlab.cli.main import app

SPEC = """controller = "bsc"
objective = "rms_epose"
population = 4
generations = 2
seed = 2
[scenario]
robot = "turtlebot3_burger"
duration = 1.0
control = { rate = 30.0 }
trajectory = { type = "circle", radius = 0.5, omega = 0.2 }
[validate]
top = 3
"""


def test_tune_validates_the_best_distinct_gain_sets_in_mujoco(tmp_path):
    path = tmp_path / "spec.toml"
    path.write_text(SPEC)
    result = cli_runner().invoke(app, ["tune", str(path), "--json", "-q"])
    assert result.exit_code == 0, result.output
    validation = json.loads(result.stdout)["validation"]
    assert validation["engine"] == "mujoco" and len(validation["sets"]) == 3
    for entry in validation["sets"]:
        assert entry["ratio"] == pytest.approx(entry["mujoco"] / entry["wmrlab"])
    text = cli_runner().invoke(app, ["tune", str(path), "-q"]).stdout
    assert "Validated in mujoco: the 3 best distinct gain sets" in text and "Spearman" in text
