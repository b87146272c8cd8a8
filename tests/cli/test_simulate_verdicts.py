"""`wmrlab simulate` prints the run's verdicts (wmrlab.core.limits, as the API's) under its metrics."""

from __future__ import annotations

import json

import numpy as np
from tests.cli_runner import cli_runner

from wmrlab.cli.main import app
from wmrlab.core.limits import LOST_TRACKING_EPOSE, THESIS_TORQUE_MAX

LINEAR = 'controller = "bsc_npid"\nduration = 3.0\n[trajectory]\ntype = "linear"\n'


def _simulate(tmp_path, text: str, *options: str):
    path = tmp_path / "run.toml"
    path.write_text(text)
    result = cli_runner().invoke(app, ["simulate", str(path), *options])
    assert result.exit_code == 0, result.output
    return result.output


def _verdicts(output: str) -> list[str]:
    return [line.removeprefix("verdict: ") for line in output.splitlines() if line.startswith("verdict: ")]


def test_a_peak_torque_beyond_table_3_1_is_said_with_its_ratio(tmp_path):
    metrics = json.loads(_simulate(tmp_path, LINEAR, "--json"))["metrics"]
    verdicts = _verdicts(_simulate(tmp_path, LINEAR))
    assert metrics["peak_torque"] > THESIS_TORQUE_MAX
    ratio = metrics["peak_torque"] / THESIS_TORQUE_MAX
    assert verdicts == [f"peak torque {metrics['peak_torque']:.4g} N·m is {ratio:.3g} × the actuators' "
                        "limit of 20.45 N·m (Table 3.1 τ_max)"]


def test_lost_tracking_is_said_when_the_run_ends_far_off(tmp_path):
    text = LINEAR + f"[robot]\ntorque_limit = {THESIS_TORQUE_MAX}\n"
    metrics = json.loads(_simulate(tmp_path, text, "--json"))["metrics"]
    verdicts = _verdicts(_simulate(tmp_path, text))
    assert not metrics["diverged"] and metrics["final_epose"] > LOST_TRACKING_EPOSE
    assert verdicts[0].startswith(f"lost tracking: e_pose reaches {metrics['final_epose']:.3g} m")
    assert not any(v.startswith("peak torque") for v in verdicts)  # saturated at the limit, not beyond it


def test_the_reference_faster_than_the_robots_top_speed_is_said(tmp_path):
    text = 'controller = "bsc"\nduration = 1.0\nrobot = "turtlebot3_burger"\n[trajectory]\ntype = "linear"\n'
    series = tmp_path / "series.csv"
    output = _simulate(tmp_path, text, "-o", str(series))
    data = np.genfromtxt(series, delimiter=",", names=True)
    speed = np.max(np.hypot(np.diff(data["x_r"]), np.diff(data["y_r"])) / np.diff(data["t"]))
    assert speed > 0.22  # the linear reference is faster than the Burger's published 0.22 m/s
    assert (f"the reference moves at up to {speed:.3g} m/s, above the robot's top speed of 0.22 m/s "
            "(turtlebot3_burger's published top speed)") in _verdicts(output)


def test_a_run_at_a_limit_says_the_share_of_time(tmp_path):
    text = LINEAR + '[actuator]\ntype = "dc_motor"\n[control]\nrate = 100.0\n'
    metrics = json.loads(_simulate(tmp_path, text, "--json"))["metrics"]
    verdicts = _verdicts(_simulate(tmp_path, text))
    for name, words in (("current_limit_time", "the current limit I_max"),
                        ("voltage_limit_time", "the voltage limit V_max")):
        said = f"at {words} {100 * metrics[name]:.3g} % of the time"
        assert (said in verdicts) == (metrics[name] > 0), (name, verdicts)
    assert metrics["current_limit_time"] > 0 or metrics["voltage_limit_time"] > 0


def test_the_json_carries_the_verdicts_the_table_prints(tmp_path):
    text = 'controller = "bsc"\nduration = 1.0\n[trajectory]\ntype = "linear"\n[control]\nrate = 50.0\n'
    document = json.loads(_simulate(tmp_path, text, "--json"))
    kinds = [v["kind"] for v in document["verdicts"]]
    assert document["metrics"]["diverged"] and kinds[0] == "diverged"  # printed on stderr by the table
    printed = _verdicts(_simulate(tmp_path, text))
    assert printed == [v["text"] for v in document["verdicts"][1:]]
    assert "sample_rate" in kinds  # BSC's k2 = 87.08 1/s held over 20 ms
