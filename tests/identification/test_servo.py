"""A velocity-commanded robot's drive as wmrlab's velocity servo, from a log of known truth: each wheel's
speed the exact first-order lag (scipy's lsim) of its setpoint (v_c ± L ω_c)/r clipped at a known speed limit,
logged at 50 Hz as CSV without torques, with a gap."""

from __future__ import annotations

import numpy as np
import pytest

from tests.logs.bags import write_csv
from wmrlab.core.motor import Actuator
from wmrlab.identification import identify_servo
from wmrlab.logs import read_log
from wmrlab.scenario import robots

T_SERVO, LIMIT = 0.15, 6.0  # s, rad/s
THESIS = robots.get("thesis").robot


def _servo_log(limit: float) -> dict[str, np.ndarray]:
    from scipy import signal

    r, L = THESIS.wheel_radius, THESIS.half_track
    t = np.arange(0.0, 30.0, 0.001)
    v_c = 0.45 + 0.4 * np.sin(0.4 * t)  # up to 0.85 m/s: 6.3 rad/s on the wheels, beyond a 6 rad/s limit
    w_c = 0.6 * np.sin(0.9 * t)
    lag = ([1.0], [T_SERVO, 1.0])
    right = signal.lsim(lag, np.clip((v_c + L * w_c) / r, -limit, limit), t)[1]
    left = signal.lsim(lag, np.clip((v_c - L * w_c) / r, -limit, limit), t)[1]
    channels = {"t": t, "v_c": v_c, "omega_c": w_c, "v": r * (right + left) / 2,
                "omega": r * (right - left) / (2 * L)}
    channels = {k: a[::20] for k, a in channels.items()}
    keep = (channels["t"] < 9.0) | (channels["t"] >= 9.4)
    return {k: a[keep] for k, a in channels.items()}


def test_a_saturating_log_gives_the_servo_lag_and_its_speed_limit(tmp_path):
    base = Actuator("velocity_servo")
    servo = identify_servo(read_log(write_csv(tmp_path / "sat.csv", _servo_log(LIMIT))), THESIS, base)
    assert servo.time_constant == pytest.approx(T_SERVO, rel=0.03)
    assert servo.speed_limit_from_log and servo.speed_limit == pytest.approx(LIMIT, rel=0.03)
    assert servo.servo_torque_limit == base.servo_torque_limit
    free = identify_servo(read_log(write_csv(tmp_path / "free.csv", _servo_log(1e3))), THESIS, base)
    assert free.time_constant == pytest.approx(T_SERVO, rel=0.03)
    assert not free.speed_limit_from_log and free.speed_limit == base.speed_limit


def test_identify_writes_the_velocity_servo_into_the_robot_file(tmp_path):
    import tomllib

    from tests.cli_runner import cli_runner
    from wmrlab.cli.main import app
    from wmrlab.scenario.realism import ActuatorSpec
    from wmrlab.scenario.robot import RobotSpec

    path, out = write_csv(tmp_path / "drive.csv", _servo_log(LIMIT)), tmp_path / "robot.toml"
    done = cli_runner().invoke(app, ["identify", str(path), "-o", str(out)])
    assert done.exit_code == 0 and "velocity servo" in done.output, done.output
    document = tomllib.loads(out.read_text())
    actuator = ActuatorSpec(**document["actuator"]).build()
    assert actuator.is_servo and actuator.speed_time_constant == pytest.approx(T_SERVO, rel=0.03)
    assert actuator.speed_limit == pytest.approx(LIMIT, rel=0.03)
    assert RobotSpec(**document["robot"]).build().mass == THESIS.mass
