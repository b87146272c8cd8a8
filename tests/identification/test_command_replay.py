"""Replay of a velocity-commanded log, against a log of known truth: 8 s of a TurtleBot3 Burger in velocity mode
(its preset's servo, T_v = 0.05 s, controlled at 100 Hz) written at 100 Hz as CSV without torques, with a gap.
Through the true servo the replay reproduces the log; through a servo four times slower it does not. The
robot file `wmrlab identify -o` writes for such a log is a robot `wmrlab replay` and a scenario take with its
servo."""

from __future__ import annotations

import dataclasses
import json

import pytest

import wmrlab
from tests.cli_runner import cli_runner
from tests.logs.bags import run_channels, write_csv
from wmrlab.cli.main import app
from wmrlab.errors import SpecError
from wmrlab.identification import replay_log
from wmrlab.identification.command_replay import BY_COMMANDS
from wmrlab.identification.replay import BY_TORQUES
from wmrlab.logs import read_log
from wmrlab.scenario import robots

BURGER = robots.get("turtlebot3_burger")
FIGURES = ("rms_v", "rms_omega", "rms_pose", "rms_theta")


@pytest.fixture(scope="module")
def channels():
    run = wmrlab.simulate({"controller": "bsc", "robot": "turtlebot3_burger", "duration": 8.0,
                           "initial_pose": [0.03, -0.03, 0.1], "gains": {"kx": 2.0, "ky": 30.0, "kth": 5.0},
                           "trajectory": {"type": "circle", "radius": 0.5, "omega": 0.3},
                           "actuator": {"type": "velocity_servo"}, "control": {"rate": 100.0}})
    return run_channels(run, every=10, drop=(4.0, 4.3))


@pytest.fixture(scope="module")
def commanded(channels, tmp_path_factory):
    """The log without its torques: what a velocity-commanded robot logs."""
    path = tmp_path_factory.mktemp("commanded") / "drive.csv"
    return write_csv(path, {k: a for k, a in channels.items() if not k.startswith("tau")})


def test_the_commands_replay_through_the_true_servo_and_not_a_slower_one(channels, commanded, tmp_path):
    log = read_log(commanded)
    true = replay_log(log, BURGER.robot, BURGER.servo)
    assert true.driven_by == BY_COMMANDS and true.samples == 771  # 801 samples, 30 in the gap
    assert true.rms_v < 5e-4 and true.rms_omega < 5e-4 and true.rms_pose < 5e-4 and true.rms_theta < 1e-3
    assert "within the servo's ±1.4 N·m" in true.notes[0]
    slow = replay_log(log, BURGER.robot, dataclasses.replace(BURGER.servo, speed_time_constant=0.2))
    for name in FIGURES:
        assert slow.figures()[name] > 20 * true.figures()[name], name
    with_torques = replay_log(read_log(write_csv(tmp_path / "torques.csv", channels)), BURGER.robot,
                              BURGER.servo)
    assert with_torques.driven_by == BY_TORQUES


def test_a_log_with_neither_torques_nor_commands_is_named(channels, tmp_path):
    bare = {k: a for k, a in channels.items() if not k.startswith(("tau", "v_c", "omega_c"))}
    with pytest.raises(SpecError) as caught:
        replay_log(read_log(write_csv(tmp_path / "bare.csv", bare)), BURGER.robot, BURGER.servo)
    assert caught.value.field == "log"
    assert "neither wheel torques" in str(caught.value) and "/cmd_vel" in str(caught.value)


def test_the_identified_robot_file_replays_and_simulates_with_its_servo(commanded, tmp_path):
    runner, robot_file = cli_runner(), tmp_path / "burger.toml"
    done = runner.invoke(app, ["identify", str(commanded), "--robot", "turtlebot3_burger", "-o", str(robot_file)])
    assert done.exit_code == 0, done.output
    done = runner.invoke(app, ["replay", str(commanded), "--robot", str(robot_file)])
    assert done.exit_code == 0, done.output
    assert f"driven by: {BY_COMMANDS}" in done.output and "RMS pose m" in done.output
    done = runner.invoke(app, ["replay", str(commanded), "--robot", str(robot_file), "--json"])
    figures = json.loads(done.output)
    assert figures["driven_by"] == BY_COMMANDS and figures["samples"] == 771
    identified = figures["servo"]["speed_time_constant"]
    assert identified == pytest.approx(BURGER.servo.speed_time_constant, rel=0.05)
    assert figures["rms_v"] < 5e-4 and figures["rms_pose"] < 5e-4

    scenario = tmp_path / "scenario.toml"
    scenario.write_text('controller = "bsc"\nrobot = "burger.toml"\nduration = 0.5\n[control]\nrate = 100.0\n'
                        '[trajectory]\ntype = "circle"\nradius = 0.5\nomega = 0.3\n')
    run = wmrlab.simulate(scenario)
    actuator = run.spec.to_setup().actuator
    assert actuator.is_servo and actuator.speed_time_constant == identified
    assert not run.metrics["diverged"]
    scenario.write_text(scenario.read_text() + '[actuator]\ntype = "ideal"\n')  # the scenario's own wins
    assert wmrlab.simulate(scenario).spec.to_setup().actuator.type == "ideal"
