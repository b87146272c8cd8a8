"""`wmrlab simulate` on `as_built = true`: the same series as the preset's layers written out by hand."""

from __future__ import annotations

import json

from tests.cli_runner import cli_runner

from wmrlab.cli.main import app
from wmrlab.scenario import robots

HEAD = 'controller = "bsc"\nduration = 0.3\nrobot = "turtlebot3_burger"\n'


def _series(tmp_path, name: str, text: str) -> str:
    path, series = tmp_path / f"{name}.toml", tmp_path / f"{name}.csv"
    path.write_text(text)
    result = cli_runner().invoke(app, ["simulate", str(path), "-o", str(series)])
    assert result.exit_code == 0, result.output
    return series.read_text()


def _by_hand(preset, control: str = "") -> str:
    motor = "\n".join(f"{key} = {value!r}" if isinstance(value, float) else f'{key} = "{value}"'
                      for key, value in preset.motor.as_dict().items())
    return (f"{HEAD}[actuator]\n{motor}\n[control]\n{control or f'rate = {preset.control_rate!r}'}\n"
            f"[sensors]\nencoder_ticks = {preset.encoder_ticks}\n")


def test_as_built_runs_the_series_of_its_layers_written_by_hand(tmp_path):
    preset = robots.get("turtlebot3_burger")
    built = _series(tmp_path, "built", HEAD + "as_built = true\n")
    assert built == _series(tmp_path, "hand", _by_hand(preset))
    assert built != _series(tmp_path, "body", HEAD)  # the layers change the run


def test_an_override_wins_over_the_preset_and_runs_as_written(tmp_path):
    preset = robots.get("turtlebot3_burger")
    built = _series(tmp_path, "built", HEAD + "as_built = true\n[control]\nrate = 50.0\n")
    assert built == _series(tmp_path, "hand", _by_hand(preset, "rate = 50.0"))
    path = tmp_path / "built.toml"
    scenario = json.loads(cli_runner().invoke(app, ["simulate", str(path), "--json"]).output)["scenario"]
    assert scenario["control"]["rate"] == 50.0 and scenario["dt"] == 0.001 and scenario["as_built"] is True
