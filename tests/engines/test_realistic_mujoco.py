"""The realistic reproduction's MuJoCo column: each comparison run on the thesis robot with its motors and on
the TurtleBot3 Burger as built, with MuJoCo as the plant."""

from __future__ import annotations

import pytest

from wmrlab.core import simulate
from wmrlab.paths import experiments_dir
from wmrlab.thesis.realistic import on_the_machine
from wmrlab.thesis.realistic_engine import ENGINE_ROBOTS, in_mujoco, mujoco_columns

GAINS = {"kx": 2.0, "ky": 4.0, "kth": 3.0, "kp1": 8.0, "ki1": 0.5, "kd1": 0.2, "kp2": 8.0, "ki2": 0.5, "kd2": 0.2}
SOURCE = experiments_dir() / "thesis" / "linear-origin-bsc_npid.toml"


@pytest.fixture(scope="module")
def directory(tmp_path_factory):
    """One comparison row of Table 5.10, its scenario cut to 2 s."""
    path = tmp_path_factory.mktemp("thesis")
    (path / "tables.toml").write_text('[[row]]\ntable = "5.10"\nscenario = "short.toml"\nthesis = [0, 0, 0, 0]\n')
    (path / "short.toml").write_text(SOURCE.read_text().replace("duration = 10.0", "duration = 2.0"))
    return path


def test_each_robot_runs_in_mujoco_as_built_at_the_stated_rate(directory):
    from wmrlab.scenario import load_scenario

    spec = load_scenario(directory / "short.toml")
    thesis, burger = (in_mujoco(spec, 100.0, GAINS, robot).to_setup() for robot in ENGINE_ROBOTS)
    for setup in (thesis, burger):
        assert setup.engine is not None and setup.engine.name == "mujoco" and setup.actuator.is_motor
        assert setup.control.rate == 100.0 and setup.gains.kp1 == 8.0 and setup.duration == 2.0
    assert thesis.robot.mass == 120.0 and thesis.actuator.current_limit == 4.0
    assert burger.robot.mass == 1.0 and burger.actuator.gear_ratio == 258.5 and burger.sensors.encoder_ticks == 4096


def test_the_column_has_every_gain_set_on_every_robot_and_agrees_with_wmrlabs_machine(directory):
    cells = mujoco_columns(100.0, {"bsc_npid": GAINS}, directory)
    assert {(c.gains, c.robot) for c in cells} == {(g, r) for g in ("thesis", "tuned") for r in ENGINE_ROBOTS}
    tuned = next(c for c in cells if c.gains == "tuned" and c.robot == "thesis")
    from wmrlab.scenario import load_scenario

    own = simulate(on_the_machine(load_scenario(directory / "short.toml"), 100.0, GAINS).to_setup()).metrics
    assert tuned.diverged_at is None
    # a start at the current limit, turning 1.9 rad/s towards a 2.2-m/s reference: MuJoCo's wheels slip
    # (median slip 0.02) where wmrlab's wheels cannot, and the robot lags 15 % less
    assert tuned.rms_epose == pytest.approx(own.rms_epose, rel=0.25)
    assert all(c.as_dict()["status"] for c in cells)
