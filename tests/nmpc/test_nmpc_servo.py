"""NMPC on a velocity servo: the TurtleBot3 Burger in velocity mode follows NMPC's velocity command (the
servo's first-order lag of its setpoints, in closed form), planned within the servo's speed limit, and closes
an offset along a circle."""

from __future__ import annotations

import numpy as np
import pytest

from wmrlab.core import SimulationSetup, simulate
from wmrlab.core.control_rate import SampledControl
from wmrlab.core.trajectories import Circle
from wmrlab.scenario.robots.turtlebot3_burger import PRESET

SERVO, ROBOT = PRESET.servo, PRESET.robot  # T_v 50 ms, speed limit 5.97 rad/s, torque limit 1.4 N·m
STEPS_PER_SAMPLE = 34  # dt = 1/1020 s under the 30-Hz controller
OFFSET = 0.05  # m behind the reference on its path


@pytest.fixture(scope="module")
def run():
    setup = SimulationSetup("nmpc", robot=ROBOT, actuator=SERVO, control=SampledControl(30.0),
                            dt=1.0 / (30.0 * STEPS_PER_SAMPLE), duration=1.0, trajectory=Circle(radius=0.5, omega=0.2),
                            initial_pose=(-OFFSET, 0.0, 0.0))
    return setup, simulate(setup)


def test_the_servo_follows_its_velocity_command(run):
    """Held over a sample T_s, each wheel's setpoint (v_c ± L ω_c)/r (within the speed limit) is reached as the
    lag's closed form φ̇* + (φ̇ − φ̇*) e^{−T_s/T_v}; the torques recorded are the servo's, within its limit."""
    setup, result = run
    rows = np.arange(0, len(result.series), STEPS_PER_SAMPLE)
    decay = np.exp(-STEPS_PER_SAMPLE * setup.dt / SERVO.speed_time_constant)
    for sign in (1.0, -1.0):
        speed = (result["v"] + sign * ROBOT.half_track * result["omega"]) / ROBOT.wheel_radius
        planned = (result["v_c"] + sign * ROBOT.half_track * result["omega_c"]) / ROBOT.wheel_radius
        assert np.abs(planned).max() <= SERVO.speed_limit * (1.0 + 1e-6)  # the chase runs at the limit
        setpoint = np.clip(planned, -SERVO.speed_limit, SERVO.speed_limit)
        now, later = rows[:-1], rows[1:]
        followed = setpoint[now] + (speed[now] - setpoint[now]) * decay
        assert np.abs(speed[later] - speed[now]).max() > 1.0  # rad/s: the command moves the wheels
        assert np.abs(followed - speed[later]).max() < 1e-6
    np.testing.assert_array_equal(result["tau_c_r"], result["tau_r"])
    assert np.abs(result["tau_r"]).max() <= SERVO.servo_torque_limit


def test_it_closes_the_offset_on_the_burger(run):
    setup, result = run
    e_pose = np.hypot(result["e_x"], result["e_y"])
    assert not result.metrics.diverged and np.isfinite(result.series).all()
    assert e_pose[0] == pytest.approx(OFFSET) and e_pose.max() < 1.1 * OFFSET
    chase = e_pose[np.round(np.arange(0.1, 0.85, 0.1) / setup.dt).astype(int)]  # every 0.1 s to 0.8 s
    assert np.all(np.diff(chase) < 0.0)  # measured 0.050 m at 0.1 s to 0.0023 m at 0.8 s
    assert e_pose[-1] < 0.2 * OFFSET  # measured 0.0036 m at 1 s
