"""`[actuator] type = "velocity_servo"`: a drive commanded in wheel speeds with its own first-order speed loop.
Its step response is the closed form's; a TurtleBot3 Burger in velocity mode at 30 Hz tracks within its top
speed; the runtime's and the C export's wheel-speed output are the setpoints the run sent; a scenario without a
servo is stored as before."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tests.runtime.c_compiler import CController, compile_library
from wmrlab.core.control_rate import SampledControl
from wmrlab.core.motor import Actuator
from wmrlab.core.runtime import SteppingController
from wmrlab.core.setup import SimulationSetup
from wmrlab.core.simulate import reference_table, simulate
from wmrlab.core.trajectories import Circle
from wmrlab.deploy.c_export import export_c
from wmrlab.errors import SpecError
from wmrlab.scenario import ScenarioSpec, robots

BURGER = {"controller": "bsc", "robot": "turtlebot3_burger", "duration": 20.0, "initial_pose": [0.03, -0.03, 0.1],
          "trajectory": {"type": "circle", "radius": 0.5, "omega": 0.3}, "gains": {"kx": 2.0, "ky": 30.0, "kth": 5.0},
          "actuator": {"type": "velocity_servo"}, "control": {"rate": 30.0}}


def wheel_speeds(run, setup):
    r, half_track = setup.robot.wheel_radius, setup.robot.half_track
    return (run["v"] + half_track * run["omega"]) / r, (run["v"] - half_track * run["omega"]) / r


def test_a_held_setpoint_is_followed_as_a_first_order_lag():
    servo = Actuator("velocity_servo", speed_time_constant=0.05, speed_limit=50.0, servo_torque_limit=1e4)
    setup = SimulationSetup("bsc", trajectory=Circle(radius=0.5, omega=0.2), duration=0.1,
                            control=SampledControl(50.0), actuator=servo)
    run = simulate(setup)
    r, half_track = setup.robot.wheel_radius, setup.robot.half_track
    target_r = (run["v_c"][0] + half_track * run["omega_c"][0]) / r  # the first sample's setpoints, held 20 ms
    target_l = (run["v_c"][0] - half_track * run["omega_c"][0]) / r
    lag = 1.0 - math.exp(-0.02 / 0.05)
    right, left = wheel_speeds(run, setup)
    assert right[20] == pytest.approx(target_r * lag, rel=1e-8) and left[20] == pytest.approx(target_l * lag, rel=1e-8)
    assert run.metrics.peak_current == 0.0  # no motor voltages or currents with a servo


def test_turtlebot3_in_velocity_mode_at_30_hz_tracks_within_its_top_speed():
    spec = ScenarioSpec.parse(BURGER)
    setup = spec.to_setup()
    servo = robots.get("turtlebot3_burger").servo
    assert setup.actuator == servo and servo.speed_limit == pytest.approx(57.0 * 2 * math.pi / 60)
    run = simulate(setup)
    right, left = wheel_speeds(run, setup)
    assert not run.metrics.diverged and run.metrics.final_epose < 0.02
    assert max(np.abs(right).max(), np.abs(left).max()) <= servo.speed_limit * (1 + 1e-9)
    assert run.metrics.peak_torque <= servo.servo_torque_limit
    assert np.abs(run["v"]).max() <= robots.get("turtlebot3_burger").max_speed


def test_runtime_and_c_give_the_setpoints_the_run_sent(tmp_path):
    setup = ScenarioSpec.parse({**BURGER, "duration": 3.0, "sensors": {"encoder_ticks": 4096}}).to_setup()
    run = simulate(setup)
    per_sample = setup.control.steps_per_sample(setup.dt)
    ref = reference_table(setup.trajectory, setup.dt, setup.steps)
    rows = np.arange(0, len(run.series), per_sample)
    r, half_track, top = setup.robot.wheel_radius, setup.robot.half_track, setup.actuator.speed_limit
    sent = np.column_stack([(run["v_c"][rows] + half_track * run["omega_c"][rows]) / r,
                            (run["v_c"][rows] - half_track * run["omega_c"][rows]) / r])
    runtime = SteppingController(setup, output="wheel_speed")
    for name, text in export_c(runtime).files().items():
        (tmp_path / name).write_text(text)
    c_law = CController(compile_library(tmp_path))
    for law in (runtime, c_law):
        law.reset()
        out = np.array([law.step(run["t"][k], (run["x"][k], run["y"][k], run["theta"][k]),
                                 (run["v_m"][k], run["omega_m"][k]), ref[2 * k]) for k in rows])
        np.testing.assert_allclose(out, sent, rtol=1e-9, atol=1e-12)
    assert np.abs(sent).max() < top  # within the servo's limit: what was sent is what the law said


def test_a_scenario_without_a_servo_is_stored_as_before():
    dc = ScenarioSpec.parse({"controller": "bsc", "actuator": {"type": "dc_motor"}}).normalised()["actuator"]
    assert set(dc) == {"type", "resistance", "inductance", "torque_constant", "back_emf_constant", "gear_ratio",
                       "voltage_limit", "current_limit"}
    servo = ScenarioSpec.parse(BURGER).normalised()["actuator"]
    assert set(servo) == {"type", "speed_time_constant", "speed_limit", "servo_torque_limit"}
    assert "actuator" not in ScenarioSpec.parse({"controller": "bsc"}).normalised()


def test_what_a_servo_cannot_do_is_named():
    with pytest.raises(SpecError, match="actuator.speed_limit"):
        Actuator("velocity_servo", speed_limit=0.0)
    with pytest.raises(SpecError, match="the servo's T_v"):
        SimulationSetup("bsc", dt=0.01, actuator=Actuator("velocity_servo", speed_time_constant=0.001))
