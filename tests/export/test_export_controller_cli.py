"""`wmrlab export controller`: the C files into a directory, the ROS 2 parameter file and JSON with the
scenario's (or a stored run's) gains, rate and limits, and an error naming the option for what it cannot do."""

from __future__ import annotations

import json
import math

import pytest
import yaml

from tests.cli_runner import cli_runner
from tests.runtime.test_lab_controller import stored  # noqa: F401 - the stored sampled run fixture
from wmrlab.cli.main import app
from wmrlab.errors import WmrlabError
from wmrlab.scenario import ScenarioSpec


def invoke(*args: str):
    return cli_runner().invoke(app, ["export", "controller", *args])


def test_c_into_a_directory_with_the_presets_gains(tmp_path):
    result = invoke("thesis/linear-origin-bsc_pid", "--language", "c", "-o", str(tmp_path / "out"))
    assert result.exit_code == 0, result.output
    header = (tmp_path / "out" / "wmr_controller.h").read_text()
    assert "scenario thesis/linear-origin-bsc_pid" in header and "#define WMR_GAIN_KP1 48.121 " in header
    assert "wmr_controller_step(void *state" in (tmp_path / "out" / "wmr_controller.c").read_text()


def test_ros2_parameters_of_a_stored_run(stored):  # noqa: F811
    url, run_id, spec = stored
    result = invoke("--run", str(run_id), "--db", url, "--format", "ros2-params", "--node", "burger_tracker")
    assert result.exit_code == 0, result.output
    document = yaml.safe_load(result.stdout)
    parameters = document["burger_tracker"]["ros__parameters"]
    assert parameters["gains"] == spec.full_gains() and parameters["gains"]["kx"] == 20.0
    assert parameters["rate"] == 250.0 and parameters["period"] == 0.004 and parameters["delay"] == 1
    assert parameters["limits"]["torque"] == 1000.0 and parameters["controller"] == "bsc_npid"
    assert result.stdout.startswith(f"# BSC+NPID from run {run_id}")


def test_json_with_an_unlimited_torque_as_null(tmp_path):
    target = tmp_path / "gains.json"
    result = invoke("thesis/linear-origin-bsc", "--format", "json", "--output", "wheel_speed", "-o", str(target))
    assert result.exit_code == 0, result.output
    data = json.loads(target.read_text())
    spec = ScenarioSpec.parse({"controller": "bsc"})
    assert data["gains"] == spec.full_gains() and data["output"] == "wheel_speed"
    assert data["limits"]["torque"] is None and math.isclose(data["rate"], 1000.0)
    assert data["provenance"] == "scenario thesis/linear-origin-bsc"


@pytest.mark.parametrize("args, message", [
    (("thesis/linear-origin-bsc", "--format", "yaml"), "--format: got 'yaml'; allowed: c, ros2-params, json"),
    (("thesis/linear-origin-bsc", "--language", "rust"), "--language: got 'rust'; allowed: c"),
    (("thesis/linear-origin-bsc", "--language", "c"), "-o: got None; the C export is two files"),
    (("--format", "json"), "give a scenario file or preset name, or --run ID / --tuning ID"),
    (("thesis/linear-origin-bsc", "--format", "json", "--output", "volts"), "output: got 'volts'; allowed"),
    (("thesis/linear-origin-bsc", "--format", "ros2-params", "--node", "1node"), "node: got '1node'"),
])
def test_what_it_cannot_do_is_named(args, message):
    result = invoke(*args)
    assert result.exit_code != 0 and isinstance(result.exception, WmrlabError), result.output
    assert message in str(result.exception)
