"""`wmrlab export mjcf --robot NAME -o FILE`: the generated model of a preset, which MuJoCo compiles with the
preset's mass, wheel inertia and friction loss."""

from __future__ import annotations

import mujoco
import pytest

from tests.cli_runner import cli_runner
from wmrlab.cli.main import app
from wmrlab.errors import SpecError
from wmrlab.scenario import robots


def test_the_exported_model_compiles_with_the_presets_mass_and_wheels(tmp_path):
    out = tmp_path / "robot.xml"
    result = cli_runner().invoke(app, ["export", "mjcf", "--robot", "turtlebot3_burger", "-o", str(out)])
    assert result.exit_code == 0, result.output
    model = mujoco.MjModel.from_xml_path(str(out))
    robot = robots.get("turtlebot3_burger").robot
    assert sum(model.body_mass) == pytest.approx(robot.mass)
    wheel = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, "wheel_right")
    dof = model.jnt_dofadr[wheel]
    assert model.dof_armature[dof] == pytest.approx(robot.wheel_inertia)
    assert model.dof_frictionloss[dof] == pytest.approx(robot.wheel_friction[0])
    assert model.nu == 2


def test_an_unknown_preset_is_named_with_the_presets():
    result = cli_runner().invoke(app, ["export", "mjcf", "--robot", "no_such_robot"])
    assert isinstance(result.exception, SpecError)  # `wmrlab` prints it as one line (cli.main.run)
    assert result.exception.field == "--robot" and "turtlebot3_burger" in result.exception.allowed
