"""The realism layer's velocity servo on MuJoCo's wheel joints: a held setpoint step followed as the
first-order lag's closed form at the joints' own speeds, the torque within its limit when the limit binds,
and a TurtleBot3 Burger in velocity mode against wmrlab's own plant with the same servo."""

from __future__ import annotations

import math
from dataclasses import replace

import mujoco
import numpy as np
import pytest

from wmrlab.core.control_rate import SampledControl
from wmrlab.core.engines.mujoco_plant import _Robot
from wmrlab.core.engines.servo import WheelServo
from wmrlab.core.engines.spec import PlantEngine
from wmrlab.core.setup import SimulationSetup
from wmrlab.core.simulate import kernel_parameters, realism_vector, simulate
from wmrlab.core.specialise import kernel_for
from wmrlab.core.trajectories import Circle
from wmrlab.scenario.robots.turtlebot3_burger import PRESET

DT = 1.0 / 990.0  # 33 steps per sample of the 30-Hz controller
SERVO = PRESET.servo  # T_v 50 ms, speed limit 5.97 rad/s, torque limit 1.4 N·m
SETTLED = 0.1  # s: the contacts settled (the robot starts unloaded on its wheels), the start's lag decayed


def _setup(servo=SERVO, duration: float = 5.0) -> SimulationSetup:
    return SimulationSetup("bsc", duration=duration, dt=DT, robot=PRESET.robot, control=SampledControl(30.0),
                           trajectory=Circle(radius=0.5, omega=0.2), actuator=servo, engine=PlantEngine())


def _lag(setpoints: np.ndarray, start: float, a: float) -> np.ndarray:
    """The first-order lag's exact samples for setpoints held over each step:
    φ̇_{k+1} = φ̇_k + a (φ̇*_k − φ̇_k)."""
    out = np.empty(len(setpoints))
    out[0] = start
    for k in range(len(setpoints) - 1):
        out[k + 1] = out[k] + a * (setpoints[k] - out[k])
    return out


def _step_response(servo, before, after, seconds_before=0.5, seconds_after=0.25):
    """(φ̇ at each step after the setpoints go from `before` to `after`, the torques applied) of MuJoCo's wheel
    joints under the servo, the setpoints (v_c, ω_c) of `before` held first until the wheels are settled."""
    setup = _setup(servo)
    robot, loop = _Robot(setup), kernel_for(setup.controller)
    model, data = robot.model, robot.data
    wheels = WheelServo(loop, kernel_parameters(setup), realism_vector(setup), setup.plant_params, DT)
    speeds, torques = [], []
    for command, seconds in ((before, seconds_before), (after, seconds_after)):
        setpoints = wheels.setpoints(*command)
        for _ in range(int(round(seconds / DT))):
            tau = wheels.torques(setpoints, robot.wheel_speeds())
            for actuator, sign, value in zip(robot.actuators, robot.signs, tau):
                data.ctrl[actuator] = sign * value
            mujoco.mj_step(model, data)
            speeds.append(robot.wheel_speeds())
            torques.append(tau)
    first = int(round(seconds_before / DT))
    return np.array(speeds[first - 1:]), np.array(torques[first:]), wheels.setpoints(*after)


def test_a_setpoint_step_is_followed_as_the_lags_closed_form_at_the_wheel_joints():
    # rolling at 0.1 m/s turning left, then turning right as fast: a wheel steps up, the other down, 2.4 rad/s
    speeds, torques, setpoints = _step_response(SERVO, (0.1, 0.5), (0.1, -0.5))
    t = DT * np.arange(len(speeds))
    for wheel in (0, 1):
        start, target = speeds[0, wheel], setpoints[wheel]
        closed = target + (start - target) * np.exp(-t / SERVO.speed_time_constant)
        step = abs(target - start)
        assert step > 2.0  # rad/s
        assert np.abs(speeds[:, wheel] - closed).max() < 0.002 * step
    assert np.abs(torques).max() < SERVO.servo_torque_limit  # the limit did not bind


def test_a_binding_torque_limit_clips_the_servo_and_slows_the_wheels():
    tight = replace(SERVO, servo_torque_limit=0.3)  # a start to 0.15 m/s takes some 0.5 N·m per wheel
    speeds, torques, setpoints = _step_response(tight, (0.0, 0.0), (0.15, 0.0), seconds_before=0.05,
                                                seconds_after=0.6)
    assert np.abs(torques).max() == pytest.approx(tight.servo_torque_limit, rel=1e-12)
    assert np.isclose(np.abs(torques), tight.servo_torque_limit).mean() > 0.2
    t = DT * np.arange(len(speeds))
    free = setpoints[0] * (1.0 - np.exp(-t / SERVO.speed_time_constant))  # the lag without the limit
    assert (speeds[:, 0] <= free + 1e-6).all() and (free - speeds[:, 0]).max() > 1.0
    assert speeds[-1, 0] == pytest.approx(setpoints[0], rel=0.01)  # and it gets there once the limit lets go


@pytest.fixture(scope="module")
def runs():
    """The Burger in velocity mode with BSC at 30 Hz on a gentle circle (0.1 m/s): (MuJoCo's, wmrlab's)."""
    setup = _setup()
    return simulate(setup), simulate(replace(setup, engine=None))


def test_the_burger_in_velocity_mode_tracks_in_mujoco_as_in_wmrlabs_plant(runs):
    mj, own = runs
    assert not mj.metrics.diverged and not own.metrics.diverged
    assert mj.metrics.rms_epose == pytest.approx(own.metrics.rms_epose, rel=0.005)
    gap = np.hypot(mj["x"] - own["x"], mj["y"] - own["y"]).max()
    assert gap < 2e-4 * np.hypot(np.diff(own["x"]), np.diff(own["y"])).sum()
    # the servo's torque is the command applied, within its limit, and about the one wmrlab's servo applies
    assert np.array_equal(mj["tau_c_r"], mj["tau_r"]) and mj.metrics.peak_torque <= SERVO.servo_torque_limit
    assert mj.metrics.peak_current == 0.0 and mj.metrics.torque_limit_time == 0.0
    assert np.sqrt(np.mean(mj["tau_r"] ** 2)) == pytest.approx(np.sqrt(np.mean(own["tau_r"] ** 2)), rel=0.02)


def test_the_wheels_follow_the_lag_of_the_setpoints_the_run_sent(runs):
    mj, _ = runs
    r, half_track, top = PRESET.robot.wheel_radius, PRESET.robot.half_track, SERVO.speed_limit
    a = -math.expm1(-DT / SERVO.speed_time_constant)
    settled = mj["t"] >= SETTLED
    for sign in (1.0, -1.0):
        wheel = (mj["v"] + sign * half_track * mj["omega"]) / r
        setpoints = np.clip((mj["v_c"] + sign * half_track * mj["omega_c"]) / r, -top, top)
        lag = _lag(setpoints, 0.0, a)
        assert np.abs(wheel - lag)[settled].max() < 1e-3 * np.abs(wheel).max()


def test_a_tunings_validation_and_a_campaigns_engine_axis_take_the_servo_to_mujoco():
    from wmrlab.campaigns.quantities import apply_to_setup
    from wmrlab.scenario import ScenarioSpec
    from wmrlab.tuning import TuningSpec
    from wmrlab.tuning.validation import validate_gains

    scenario = {"robot": "turtlebot3_burger", "duration": 0.5, "control": {"rate": 30.0},
                "actuator": {"type": "velocity_servo"},
                "trajectory": {"type": "circle", "radius": 0.5, "omega": 0.2}}
    spec = TuningSpec.parse({"controller": "bsc", "objective": "rms_epose", "scenario": scenario})
    dynamic = {"k1": 5.0, "k2": 5.0}  # genes the servo does not use
    sets = [{"kx": 2.0, "ky": 30.0, "kth": 5.0, **dynamic}, {"kx": 0.5, "ky": 2.0, "kth": 1.0, **dynamic}]
    out = validate_gains(spec, sets)
    assert len(out["sets"]) == 2
    assert all(entry["ratio"] == pytest.approx(1.0, rel=0.01) for entry in out["sets"])
    base = ScenarioSpec.parse({**scenario, "controller": "bsc"}).to_setup()
    setup = apply_to_setup(base, {"plant.engine": 1.0})  # the axis's index of MuJoCo
    assert setup.engine.name == "mujoco" and setup.actuator == SERVO
