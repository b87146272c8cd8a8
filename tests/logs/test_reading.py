"""Logs written by rosbags' own writers (rosbag2 SQLite and MCAP, rosbag1) and as CSV from a simulated run of
an off-nominal plant, read back onto one time base: every channel as the run had it, the dropped messages and
a spike reported and left NaN, and wrong topics, joints and columns named."""

from __future__ import annotations

import numpy as np
import pytest

import wmrlab
from tests.cli_runner import cli_runner
from tests.logs.bags import run_channels, write_bag1, write_bag2, write_csv
from wmrlab.cli.main import app
from wmrlab.errors import SpecError
from wmrlab.logs import LogTopics, inspect_log, read_log

DROP = (2.0, 2.3)


@pytest.fixture(scope="module")
def logged():
    run = wmrlab.simulate({"controller": "bsc", "trajectory": {"type": "eight"}, "duration": 4.0, "dt": 0.001,
                           "plant": {"mass": 132.0, "wheel_friction": [0.05, 0.01]}})
    return run, run_channels(run, every=10, drop=DROP)


WRITERS = {"rosbag2-sqlite3": lambda p, c: write_bag2(p / "log", c, "sqlite3"),
           "rosbag2-mcap": lambda p, c: write_bag2(p / "log", c, "mcap"),
           "rosbag1": lambda p, c: write_bag1(p / "log.bag", c),
           "csv": lambda p, c: write_csv(p / "log.csv", c)}


@pytest.mark.parametrize("kind", list(WRITERS))
def test_a_log_reads_back_as_the_run_logged_it(kind, logged, tmp_path):
    run, channels = logged
    series = read_log(WRITERS[kind](tmp_path, channels))
    assert series.rate == pytest.approx(100.0) and series.t[0] == 0.0 and series.t[-1] == pytest.approx(4.0)
    assert set(series.channels) == set(channels) - {"t"}
    frame = run.to_pandas()
    outside = (series.t < DROP[0] - 0.011) | (series.t > DROP[1] + 0.011)
    for name in ("x", "y", "theta", "v", "omega", "v_c", "omega_c", "tau_r", "tau_l"):
        truth = np.interp(series.t, frame.index.to_numpy(), frame[name].to_numpy())
        np.testing.assert_allclose(series.channels[name][outside], truth[outside], atol=1e-6, err_msg=name)
    inside = (series.t > DROP[0]) & (series.t < DROP[1] - 0.011)
    assert all(np.isnan(values[inside]).all() for values in series.channels.values())  # never filled
    topics = ("/joint_states", "/odom", "/cmd_vel") if kind != "csv" else ("csv",)
    assert {(g.topic, round(g.start, 2), round(g.end, 2)) for g in series.gaps} == {
        (topic, 1.99, 2.3) for topic in topics}
    frame = series.to_pandas()
    assert frame.index.name == "t" and frame.attrs["units"]["tau_r"] == "N·m"


def test_a_spike_is_an_outlier_left_out_and_a_fast_transient_is_not(logged, tmp_path):
    _, channels = logged
    spiked = {k: v.copy() for k, v in channels.items()}
    i = int(np.searchsorted(spiked["t"], 3.0))
    spiked["tau_l"][i] += 50.0
    series = read_log(write_csv(tmp_path / "spiked.csv", spiked))
    assert [(o.channel, o.time) for o in series.outliers] == [("tau_l", pytest.approx(3.0))]
    j = int(np.argmin(np.abs(series.t - 3.0)))
    assert np.isnan(series.channels["tau_l"][j]) and np.isfinite(series.channels["tau_r"][j])


def test_inspect_lists_topics_rates_and_uses(logged, tmp_path):
    path = write_bag2(tmp_path / "log", logged[1], "mcap")
    summary = inspect_log(path)
    assert [(t.topic, t.msgtype, t.read_as) for t in summary.topics] == [
        ("/cmd_vel", "geometry_msgs/msg/Twist", "cmd_vel"),
        ("/joint_states", "sensor_msgs/msg/JointState", "joint_states"),
        ("/odom", "nav_msgs/msg/Odometry", "odom")]
    assert summary.topics[0].count == len(logged[1]["t"]) and summary.duration == pytest.approx(4.0)
    assert any("identify a torque-driven robot" in use for use in summary.uses)
    done = cli_runner().invoke(app, ["log", "inspect", str(path)])
    assert done.exit_code == 0 and "/joint_states  sensor_msgs/msg/JointState" in done.output
    assert "gaps: 3" in done.output, done.output


def test_wrong_wheels_topics_and_columns_are_named(logged, tmp_path):
    path = write_bag2(tmp_path / "log", logged[1])
    with pytest.raises(SpecError) as caught:
        read_log(path, LogTopics(wheels=("right", "left")))
    assert caught.value.field == "wheels" and "wheel_left_joint" in str(caught.value)
    with pytest.raises(SpecError) as caught:
        read_log(path, LogTopics(odom="/cmd_vel", cmd_vel="/odom"))
    assert caught.value.field in ("odom", "cmd_vel") and "allowed" in str(caught.value)
    with pytest.raises(SpecError, match="wheels"):
        LogTopics(wheels=("same", "same"))
    bad = tmp_path / "bad.csv"
    bad.write_text("time,v\n0,1\n")
    with pytest.raises(SpecError) as caught:
        read_log(bad)
    assert caught.value.field == "t"
    done = cli_runner().invoke(app, ["log", "inspect", str(path), "--wheels", "a,b", "--json"])
    assert done.exit_code == 0 and "cannot" not in done.output and '"problem": "wheels: got' in done.output
