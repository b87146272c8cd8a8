"""A user's MJCF runs as it is: other joint and body names, a wheel axis the other way round, actuators of its
own; and what an inline model may not do (read from the disk)."""

from __future__ import annotations

import builtins
from dataclasses import replace

import pytest

from wmrlab.core.control_rate import SampledControl
from wmrlab.core.engines import engine_module
from wmrlab.core.engines.mjcf import MAX_MODEL_BYTES, check_self_contained
from wmrlab.core.engines.mujoco_plant import _Robot
from wmrlab.core.engines.spec import PlantEngine
from wmrlab.core.robot import RobotParams
from wmrlab.core.setup import SimulationSetup
from wmrlab.core.simulate import simulate
from wmrlab.core.trajectories import Circle
from wmrlab.errors import SpecError

# A lab's own model: the chassis frame ahead of the axle, the right wheel's joint axis pointing right (-y),
# the left one's left, velocity servos on the wheels and a position servo on a sensor mast.
LAB_MODEL = """<mujoco model="lab_robot">
  <option timestep="0.001"/>
  <worldbody>
    <geom type="plane" size="5 5 0.1" friction="0 0 0"/>
    <body name="chassis" pos="0.3 0.1 0.06">
      <freejoint/>
      <geom type="box" size="0.1 0.08 0.02" pos="0 0 0.02" mass="2.0" contype="0" conaffinity="0"/>
      <geom name="skid" type="sphere" size="0.03" pos="-0.1 0 -0.03" friction="0 0 0" condim="1" mass="0"/>
      <body name="mast" pos="0 0 0.05">
        <joint name="pan" type="hinge" axis="0 0 1"/>
        <geom type="cylinder" size="0.01 0.02" mass="0.05" contype="0" conaffinity="0"/>
      </body>
      <body name="rwheel" pos="0.05 -0.1 0">
        <joint name="drive_r" type="hinge" axis="0 -1 0" armature="0.0005"/>
        <geom type="sphere" size="0.06" mass="0.1" friction="1 0 0"/>
      </body>
      <body name="lwheel" pos="0.05 0.1 0">
        <joint name="drive_l" type="hinge" axis="0 1 0" armature="0.0005"/>
        <geom type="sphere" size="0.06" mass="0.1" friction="1 0 0"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <velocity joint="drive_r" kv="1"/>
    <velocity joint="drive_l" kv="1"/>
    <position joint="pan" kp="1"/>
  </actuator>
</mujoco>
"""
# wmrlab's description of it: 2.2 kg, wheels of 6 cm at ±10 cm, the chassis's centre 5 cm behind the axle
LAB_ROBOT = RobotParams(mass=2.3, inertia=0.02, wheel_radius=0.06, half_track=0.1, com_offset=-0.05,
                        torque_limit=2.0)


def _setup(**engine) -> SimulationSetup:
    return SimulationSetup("bsc", duration=10.0, dt=0.002, robot=LAB_ROBOT,
                           trajectory=Circle(radius=0.5, omega=0.3),
                           initial_pose=(0.0, -0.05, 0.1), control=SampledControl(50.0),
                           engine=PlantEngine(model=LAB_MODEL, wheels=("drive_r", "drive_l"), **engine))


def test_a_users_model_with_other_names_and_a_reversed_axis_runs_and_tracks():
    setup = _setup()
    robot = _Robot(setup)
    assert robot.signs == (-1, 1)  # found: a positive turn of drive_r rolls backwards
    result = simulate(setup)
    assert not result.metrics.diverged
    # it starts 5 cm off a 0.15-m/s circle, never strays further than 6 cm and ends closer
    assert result.metrics.peak_epose < 0.06 and result.metrics.final_epose < 0.04
    assert result["y"][0] == pytest.approx(-0.05, abs=1e-9)
    assert result["theta"][0] == pytest.approx(0.1, abs=1e-9)


def test_the_given_signs_are_the_ones_used():
    wrong = simulate(_setup(wheel_signs=(1, 1)))  # drive_r commanded backwards
    assert wrong.metrics.diverged or wrong.metrics.final_epose > 0.1


@pytest.mark.parametrize("text, allowed", [
    ('<mujoco><include file="robot.xml"/></mujoco>', "no <include>"),
    ('<mujoco><asset><mesh name="m" file="/etc/passwd"/></asset></mujoco>', "asset files"),
    ('<mujoco><compiler meshdir="/home"/></mujoco>', "asset files"),
    ('<!DOCTYPE x [<!ENTITY a "b">]><mujoco/>', "entities"),
    ("<robot/>", "<mujoco> at the top"),
    ("<mujoco>" + " " * MAX_MODEL_BYTES + "</mujoco>", "at most"),
])
def test_an_inline_model_that_would_read_the_disk_or_is_not_mjcf_is_refused(text, allowed):
    with pytest.raises(SpecError) as caught:
        check_self_contained(text)
    assert caught.value.field == "plant.model" and allowed in caught.value.allowed


def test_a_wheel_joint_the_model_lacks_is_named_with_the_ones_it_has():
    with pytest.raises(SpecError) as caught:
        _Robot(replace(_setup(), engine=PlantEngine(model=LAB_MODEL)))
    assert caught.value.field == "plant.wheels" and "drive_r" in caught.value.allowed


def test_without_mujoco_installed_one_error_names_the_extra(monkeypatch):
    real_import = builtins.__import__

    def without_mujoco(name, *args, **kwargs):
        if name == "mujoco":
            raise ImportError("No module named 'mujoco'")
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", without_mujoco)
    monkeypatch.delitem(__import__("sys").modules, "mujoco")
    with pytest.raises(SpecError) as caught:
        engine_module("mujoco")
    assert caught.value.field == "plant.engine" and "wmrlab[mujoco]" in caught.value.allowed
