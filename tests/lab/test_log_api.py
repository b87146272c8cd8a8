"""wmrlab.log: a robot's log of known truth (a 3-s simulated run of the thesis robot with mass +10 %, yaw
inertia +20 % and gear friction, written as CSV at 100 Hz) as a run's DataFrame, identified, simulated from,
replayed and drawn beside the run; a velocity-commanded log identified as its servo."""

from __future__ import annotations

import tomllib

import numpy as np
import pytest

import wmrlab
from tests.identification.test_identify import PLANT, TRUTH
from tests.identification.test_servo import LIMIT, T_SERVO, _servo_log
from tests.logs.bags import run_channels, write_csv
from wmrlab.errors import SpecError

EVERY = 10  # the log keeps every 10th sample of the 1-kHz run


@pytest.fixture(scope="module")
def run():
    return wmrlab.simulate({"controller": "bsc", "gains": {"k1": 5.0, "k2": 5.0},
                            "trajectory": {"type": "eight"}, "duration": 3.0, "dt": 0.001, "plant": PLANT})


@pytest.fixture(scope="module")
def log(run, tmp_path_factory):
    return wmrlab.log(write_csv(tmp_path_factory.mktemp("log") / "robot.csv", run_channels(run, every=EVERY)))


@pytest.fixture(scope="module")
def identified(log):
    return log.identify("thesis")


def test_the_log_has_the_run_s_values_at_the_logged_times(run, log):
    frame, simulated = log.to_pandas(), run.to_pandas().iloc[::EVERY]
    np.testing.assert_allclose(frame.index, simulated.index, rtol=0, atol=1e-9)
    for channel in ("v", "omega", "x", "tau_r"):
        np.testing.assert_allclose(frame[channel], simulated[channel], rtol=1e-9, atol=1e-9)
        assert frame.attrs["units"][channel] == simulated.attrs["units"][channel]
    assert frame.index.name == "t" and frame.attrs["source"] == "robot.csv"
    assert log.summary["duration"] == pytest.approx(3.0)
    assert "wheel torques and speeds: identify a torque-driven robot" in log.summary["uses"]


def test_identify_gives_the_truth_and_a_robot_that_simulates(log, identified):
    estimates = identified.estimates
    for name in ("effective_mass", "yaw_inertia"):
        assert estimates.loc[name, "identified"]
        assert estimates.loc[name, "value"] == pytest.approx(TRUTH[name], rel=0.03), name
    assert identified.drive == "wheel torques" and identified.actuator is None  # no motor currents logged
    assert identified.robot["mass"] == pytest.approx(PLANT["mass"], rel=0.03)
    assert tomllib.loads(identified.robot_file())["robot"] == identified.robot  # written in full
    scenario = {"controller": "bsc", "duration": 1.0, "trajectory": {"type": "eight"}}
    simulated = wmrlab.simulate({**scenario, "robot": identified.robot})
    assert simulated.spec.robot.build().mass == identified.robot["mass"] and not simulated.metrics["diverged"]
    held = identified.heldout
    assert held["identified"]["rms_v"] < held["base"]["rms_v"]
    # the identified robot replays the log closer than the thesis preset it started from
    assert log.replay(identified)["rms_pose"] < log.replay("thesis")["rms_pose"]
    figure = identified.plot()
    assert [trace.meta["channel"] for trace in figure.data] == ["v", "omega"]
    assert figure.layout.shapes[0].x0 == held["from"]


def test_a_velocity_commanded_log_gives_its_servo(tmp_path):
    servo_log = wmrlab.log(write_csv(tmp_path / "drive.csv", _servo_log(LIMIT)))
    identified = servo_log.identify("thesis")
    assert identified.drive == "velocity servo" and identified.actuator["type"] == "velocity_servo"
    assert identified.estimates.loc["speed_time_constant", "value"] == pytest.approx(T_SERVO, rel=0.03)
    assert identified.actuator["speed_limit"] == pytest.approx(LIMIT, rel=0.03)
    assert servo_log.replay(identified)["rms_v"] < servo_log.replay("thesis")["rms_v"]


def test_plot_draws_the_log_as_its_own_run_with_the_logged_values(run, log):
    figure = wmrlab.plot([run, log], "velocities")
    runs = {trace.meta["run"] for trace in figure.data}
    assert runs == {1, 2}
    logged = {(trace.meta["panel"], trace.meta["role"]): trace
              for trace in figure.data if trace.meta["run"] == 2}
    assert all(trace.name.startswith("robot.csv") for trace in logged.values())
    for (panel, role), channel in {("v [m/s]", "run"): "v", ("v [m/s]", "command"): "v_c",
                                   ("ω [rad/s]", "run"): "omega"}.items():
        np.testing.assert_array_equal(logged[panel, role].y, log.channel(channel))
        np.testing.assert_array_equal(logged[panel, role].x, log.channel("t"))
    path = wmrlab.plot([run, log], "path")
    assert [trace.meta["role"] for trace in path.data] == ["run", "run", "reference"]  # the run's only
    np.testing.assert_array_equal(path.data[1].x, log.channel("x"))


def test_a_figure_the_log_has_no_channels_for_is_refused_by_name(run, log, tmp_path):
    with pytest.raises(SpecError) as error:
        wmrlab.plot([run, log], "errors")
    assert error.value.field == "kind" and "path, velocities, torques" in error.value.allowed
    channels = run_channels(run, every=EVERY)
    twist = wmrlab.log(write_csv(tmp_path / "twist.csv", {k: channels[k] for k in ("t", "v", "omega")}))
    with pytest.raises(SpecError) as error:
        twist.plot("torques")
    assert error.value.field == "kind" and "has v, omega" in error.value.allowed
    for call, field in ((lambda: log.identify(holdout=1.5), "holdout"),
                        (lambda: log.identify("nobody"), "robot"),
                        (lambda: wmrlab.log(tmp_path / "none.csv"), "path"),
                        (lambda: wmrlab.plot([run, "robot.csv"], "path"), "runs[1]")):
        with pytest.raises(SpecError) as error:
            call()
        assert error.value.field == field
