"""The generated MJCF in MuJoCo against answers known in closed form: a straight-line torque step, and a
Coulomb friction loss holding the robot under a smaller torque."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from wmrlab.core.engines.mjcf import generated_model
from wmrlab.core.robot import RobotParams

# A TurtleBot3-sized robot with a wheel inertia of the order of its gear-reflected rotor's
ROBOT = RobotParams(mass=1.0, inertia=0.0042, wheel_radius=0.033, half_track=0.08, com_offset=-0.032,
                    wheel_inertia=0.001)
DT = 0.001


def _run(robot: RobotParams, torque: float, seconds: float, friction: float = 1.0):
    """(t, forward displacement of the chassis, forward speed) under `torque` on both wheels from rest."""
    model = mujoco.MjModel.from_xml_string(generated_model(robot, friction, DT))
    data = mujoco.MjData(model)
    base = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "base")
    x0 = float(model.body_pos[base, 0])
    rows = []
    for _ in range(int(round(seconds / DT))):
        data.ctrl[:] = torque
        mujoco.mj_step(model, data)
        rows.append((data.time, data.xpos[base, 0] - x0, data.qvel[0]))
    return np.array(rows).T


def test_a_torque_step_accelerates_as_the_wheels_inertia_says():
    tau = 0.02  # N·m per wheel: a traction force of 0.05 N against ~5 N on the wheels, far from slip
    t, x, v = _run(ROBOT, tau, 1.0)
    r = ROBOT.wheel_radius
    expected = 2.0 * tau / (r * (ROBOT.mass + 2.0 * ROBOT.wheel_inertia / r**2))
    window = t > 0.1  # after the contacts settle
    measured = np.polyfit(t[window], v[window], 1)[0]
    assert measured == pytest.approx(expected, rel=0.01)
    # the inertia matters: without the wheels' share the acceleration would be far larger
    assert measured < 0.5 * 2.0 * tau / (ROBOT.wheel_radius * ROBOT.mass)


def test_a_coulomb_friction_loss_holds_the_robot_under_a_smaller_torque_and_yields_to_a_larger_one():
    coulomb = 0.05
    robot = RobotParams(**{**ROBOT.as_dict(), "wheel_friction": (coulomb, 0.0)})
    _, x_still, _ = _run(robot, 0.0, 1.0)
    _, x_held, v_held = _run(robot, 0.8 * coulomb, 1.0)
    t, x, v = _run(robot, 1.5 * coulomb, 1.0)
    # after 1 s under 80 % of the friction loss: within 0.1 mm of where it settles without torque, creeping at
    # less than 0.1 % of the speed that 150 % of it reaches
    assert abs(x_held[-1] - x_still[-1]) < 1e-4
    assert abs(v_held[-1]) < 1e-3 * v[-1]
    expected = 2.0 * 0.5 * coulomb / (robot.wheel_radius * robot.effective_mass)
    window = t > 0.1
    assert np.polyfit(t[window], v[window], 1)[0] == pytest.approx(expected, rel=0.01)
