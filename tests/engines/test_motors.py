"""The realism layer's DC motors between the command and the joint torque in MuJoCo: the motor's exact step
against a finely stepped one, and runs against wmrlab's own model with the same motors."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from wmrlab.core.control_rate import SampledControl
from wmrlab.core.engines.motors import WheelMotors, drive
from wmrlab.core.engines.spec import PlantEngine
from wmrlab.core.gains import gains_for
from wmrlab.core.motor import Actuator
from wmrlab.core.robot import RobotParams
from wmrlab.core.setup import SimulationSetup
from wmrlab.core.simulate import simulate
from wmrlab.core.trajectories import Circle
from wmrlab.scenario.robots.turtlebot3_burger import PRESET

DT = 1.0 / 990.0  # 33 steps per sample of the 30-Hz controller
GENTLE = Circle(radius=0.5, omega=0.2)  # 0.1 m/s, half the Burger's top speed


def _gap_over_distance(a, b) -> float:
    n = min(len(a.series), len(b.series))
    gap = np.hypot(a["x"][:n] - b["x"][:n], a["y"][:n] - b["y"][:n]).max()
    return gap / np.hypot(np.diff(b["x"]), np.diff(b["y"])).sum()


def test_one_motor_step_delivers_the_charge_of_a_thousand_small_ones():
    motor = PRESET.motor
    h, speed, volts = 0.003, 2.0, 6.0  # three electrical time constants in one step, a turning wheel
    coarse, fine = WheelMotors(motor, h), WheelMotors(motor, h / 1000)
    net = coarse.step(0, volts, speed) - coarse.damping * speed  # the torque, without the damping's share
    fine_torques = [fine.step(0, volts, speed) - fine.damping * speed for _ in range(1000)]
    assert net == pytest.approx(np.mean(fine_torques), rel=1e-4)
    assert coarse.currents[0] == pytest.approx(fine.currents[0], rel=1e-9)
    # and towards the steady current (u − k_b N_g φ̇)/R_a
    steady = (volts - motor.back_emf_constant * motor.gear_ratio * speed) / motor.resistance
    assert coarse.currents[0] == pytest.approx(steady * (1 - np.exp(-h / motor.time_constant)), rel=1e-12)


def test_the_drive_clips_the_current_then_the_voltage():
    motor = Actuator(type="dc_motor")
    u, current_limited, voltage_limited = drive(motor, 100.0, 0.0)
    assert current_limited and not voltage_limited
    assert u == pytest.approx(motor.resistance * motor.current_limit)
    u, _, voltage_limited = drive(motor, 1.0, 1e4)
    assert voltage_limited and u == motor.voltage_limit


def test_the_burger_with_its_motors_agrees_with_wmrlabs_model_on_a_gentle_circle():
    # a velocity loop well inside its margin at 30 Hz with the Burger's 0.01 kg·m² of wheel inertia
    gains = gains_for("bsc", k1=5.0, k2=5.0)
    own = SimulationSetup("bsc", gains=gains, duration=10.0, dt=DT, robot=PRESET.robot, trajectory=GENTLE,
                          control=SampledControl(30.0), actuator=PRESET.motor)
    mj, ref = simulate(replace(own, engine=PlantEngine())), simulate(own)
    assert not mj.metrics.diverged
    assert _gap_over_distance(mj, ref) < 0.01
    # the motors carry the gear friction (0.1 N·m, 0.09 A) at 2.6 V of back-EMF: currents and energy agree
    rms = {name: np.sqrt(np.mean(run["i_r"] ** 2)) for name, run in (("mj", mj), ("own", ref))}
    assert rms["mj"] == pytest.approx(rms["own"], rel=0.02) and rms["own"] > 0.05
    assert mj.metrics.electrical_energy == pytest.approx(ref.metrics.electrical_energy, rel=0.02)
    assert mj.metrics.peak_voltage == pytest.approx(ref.metrics.peak_voltage, rel=0.02)
    # the torque at the wheel is the motor's, N_g k_m i
    assert np.allclose(mj["tau_r"], PRESET.motor.gear_ratio * PRESET.motor.torque_constant * mj["i_r"])


def test_the_thesis_robot_with_its_motors_agrees_too_its_wheels_without_inertia_of_their_own():
    # B/J of the back-EMF on a wheel of 1e-3 m_w r²: about 2·10⁴ 1/s, stiff at a 1-ms step unless implicit
    own = SimulationSetup("bsc_npid", duration=20.0, robot=RobotParams(torque_limit=20.45),
                          trajectory=Circle(radius=2.0, omega=0.1), actuator=Actuator(type="dc_motor"))
    mj = simulate(replace(own, engine=PlantEngine()))
    assert not mj.metrics.diverged and mj.metrics.peak_current > 1.0
    assert _gap_over_distance(mj, simulate(own)) < 0.01
