"""Identification from logs of known truth: a simulated run of the thesis robot with mass +10 %, yaw inertia
+20 % and gear friction (0.05 N·m Coulomb, 0.01 N·m·s/rad viscous), written as real bags (rosbag2 SQLite
and ROS 1 noise-free, MCAP with measurement noise) with a dropped-message gap, identified against the thesis
preset. The truth: m_v = 132 kg (no wheel inertia), J = I − m d² = 1.2 · 15.0656 − 132 · 0.1² kg·m²."""

from __future__ import annotations

import math

import pytest

import wmrlab
from tests.cli_runner import cli_runner
from tests.logs.bags import run_channels, write_bag1, write_bag2, write_csv
from wmrlab.cli.main import app
from wmrlab.errors import SpecError
from wmrlab.identification import identify, motion, replay
from wmrlab.logs import read_log
from wmrlab.scenario import robots
from wmrlab.scenario.loading import load_scenario

BASE = robots.get("thesis").robot
PLANT = {"mass": 1.1 * BASE.mass, "inertia": 1.2 * BASE.inertia, "wheel_friction": [0.05, 0.01]}
TRUTH = {"effective_mass": PLANT["mass"],
         "yaw_inertia": PLANT["inertia"] - PLANT["mass"] * BASE.com_offset**2,
         "coulomb": 0.05, "viscous": 0.01}
NOISE = {"phi_dot_r": 0.02, "phi_dot_l": 0.02, "tau_r": 0.3, "tau_l": 0.3, "x": 0.005, "y": 0.005}
GAP = (10.0, 10.5)


@pytest.fixture(scope="module")
def eight():
    # gentle velocity gains: the torques of a robot that starts from rest, not the thesis's thousands of N·m
    return wmrlab.simulate({"controller": "bsc", "gains": {"k1": 5.0, "k2": 5.0},
                            "trajectory": {"type": "eight"}, "duration": 40.0, "dt": 0.001, "plant": PLANT})


def _assert_the_truth_within_3_percent_and_friction_within_5(result):
    for name, truth in TRUTH.items():
        estimate = result.estimate(name)
        tolerance = 0.05 if name in ("coulomb", "viscous") else 0.03
        assert estimate.identified and estimate.value == pytest.approx(truth, rel=tolerance), name


def test_a_noise_free_log_gives_the_truth_within_3_percent_and_friction_within_5(eight, tmp_path):
    log = read_log(write_bag2(tmp_path / "log", run_channels(eight, every=10, drop=GAP), "sqlite3"))
    result = identify(log, BASE, "thesis")
    _assert_the_truth_within_3_percent_and_friction_within_5(result)
    assert result.robot.mass == pytest.approx(PLANT["mass"], rel=0.03)
    assert result.robot.inertia == pytest.approx(PLANT["inertia"], rel=0.03)
    assert result.log["gaps"] == 3  # each topic's messages missing over the same half second
    held, base = result.heldout["identified"], result.heldout["base"]
    assert all(held[k] < base[k] for k in ("rms_v", "rms_omega", "rms_pose"))


def test_a_ros1_bag_of_the_same_run_gives_the_same_truth(eight, tmp_path):
    log = read_log(write_bag1(tmp_path / "log.bag", run_channels(eight, every=10, drop=GAP)))
    result = identify(log, BASE, "thesis")
    _assert_the_truth_within_3_percent_and_friction_within_5(result)
    assert result.log["gaps"] == 3 and result.source.endswith("log.bag")


def test_a_noisy_log_gives_the_truth_within_its_own_intervals(eight, tmp_path):
    channels = run_channels(eight, every=10, noise=NOISE, seed=0, drop=GAP)
    result = identify(read_log(write_bag2(tmp_path / "log", channels, "mcap")), BASE, "thesis")
    for name, truth in TRUTH.items():
        estimate = result.estimate(name)
        assert estimate.identified and estimate.contains(truth), (name, estimate)
    held, base = result.heldout["identified"], result.heldout["base"]
    assert all(held[k] < base[k] for k in ("rms_v", "rms_omega", "rms_pose"))
    assert result.refinement["done"] and result.refinement["simulation_error_after"] <= \
        result.refinement["simulation_error_before"]


def test_a_log_that_never_turns_says_the_yaw_inertia_is_not_determined(tmp_path):
    straight = wmrlab.simulate({"controller": "bsc", "gains": {"k1": 5.0, "k2": 5.0}, "duration": 12.0,
                                "trajectory": {"type": "linear"},
                                "initial_pose": [0.0, 0.0, math.atan2(2, 1)], "plant": PLANT})
    result = identify(read_log(write_csv(tmp_path / "straight.csv", run_channels(straight))), BASE, "thesis")
    yaw = result.estimate("yaw_inertia")
    assert not yaw.identified and yaw.low is None and "hardly turns" in yaw.note
    # the base's, not a guess
    assert yaw.value == pytest.approx(BASE.inertia - BASE.mass * BASE.com_offset**2)
    assert result.robot.inertia == pytest.approx(BASE.inertia - BASE.mass * BASE.com_offset**2
                                                 + result.robot.mass * BASE.com_offset**2)
    assert result.estimate("effective_mass").value == pytest.approx(TRUTH["effective_mass"], rel=0.03)


def test_the_preset_file_is_a_robot_a_scenario_names_and_replays_better(eight, tmp_path):
    bag = write_bag2(tmp_path / "log", run_channels(eight, every=10, drop=GAP))
    done = cli_runner().invoke(app, ["identify", str(bag), "--robot", "thesis",
                                     "-o", str(tmp_path / "mine.toml")])
    assert done.exit_code == 0, done.output
    assert "effective_mass" in done.output and "held-out, base" in done.output
    text = (tmp_path / "mine.toml").read_text()
    assert text.startswith("# Identified by `wmrlab identify` from the log 'log'") and "\n[robot]\n" in text
    scenario = tmp_path / "scenario.toml"
    scenario.write_text('controller = "bsc"\nrobot = "mine.toml"\nduration = 1.0\n'
                        '[trajectory]\ntype = "eight"\n')
    robot = load_scenario(scenario).robot.build()
    assert robot.mass == pytest.approx(PLANT["mass"], rel=0.03)
    assert robot.wheel_friction[0] == pytest.approx(0.05, rel=0.05)
    mine = replay(motion(read_log(bag), robot), robot).figures()
    thesis = replay(motion(read_log(bag), BASE), BASE).figures()
    assert mine["rms_pose"] < thesis["rms_pose"] / 10
    done = cli_runner().invoke(app, ["replay", str(bag), "--robot", str(tmp_path / "mine.toml"), "--json"])
    assert done.exit_code == 0 and '"rms_pose"' in done.output


def test_a_log_without_torques_and_a_robot_file_without_a_table_are_named(eight, tmp_path):
    channels = {k: v for k, v in run_channels(eight, every=50).items() if not k.startswith("tau")}
    with pytest.raises(SpecError) as caught:
        identify(read_log(write_csv(tmp_path / "no-torques.csv", channels)), BASE)
    assert caught.value.field == "log" and "torques" in str(caught.value)
    (tmp_path / "empty.toml").write_text("mass = 3.0\n")
    scenario = tmp_path / "scenario.toml"
    scenario.write_text('controller = "bsc"\nrobot = "empty.toml"\n[trajectory]\ntype = "eight"\n')
    with pytest.raises(SpecError) as caught:
        load_scenario(scenario)
    assert caught.value.field == "robot" and "[robot] table" in str(caught.value)


def test_samples_at_the_torque_limit_are_kept_out_of_the_fit(tmp_path):
    """The TurtleBot3 Burger (J_w = 0.01 kg·m², almost all of its effective mass) whose start clips at its
    1.4 N·m: the clipped samples are left out, and the rest gives the truth."""
    from dataclasses import replace

    from wmrlab.identification.plant import effective

    burger = robots.get("turtlebot3_burger").robot
    plant = {"mass": 1.1 * burger.mass, "inertia": 1.2 * burger.inertia, "wheel_friction": [0.12, 0.002]}
    run = wmrlab.simulate({"controller": "bsc", "robot": "turtlebot3_burger", "duration": 20.0,
                           "plant": plant, "trajectory": {"type": "circle", "radius": 0.5, "omega": 0.3}})
    truth = effective(replace(burger, mass=plant["mass"], inertia=plant["inertia"]))
    log = read_log(write_csv(tmp_path / "burger.csv", run_channels(run)))
    result = identify(log, burger, "turtlebot3_burger")
    assert result.fit["saturated_samples"] > 0
    assert result.estimate("effective_mass").value == pytest.approx(truth[0], rel=0.03)
    assert result.estimate("yaw_inertia").value == pytest.approx(truth[1], rel=0.03)
    assert result.estimate("coulomb").value == pytest.approx(0.12, rel=0.05)
