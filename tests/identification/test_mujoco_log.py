"""Identification from a log of MuJoCo's plant (`[plant] engine = "mujoco"`): a rigid body whose centre of
mass sits d = 0.1 m ahead of the axle, with the terms m d ω² and m d ω v that wmrlab's appendix model leaves
out. The same off-nominal thesis robot as `test_identify` (mass +10 %, yaw inertia +20 %, friction 0.05 N·m
and 0.01 N·m·s/rad); MuJoCo's wheels add 2 · 1e-3 m_w r² of their own, 0.003 kg to m_v (0.002 %). On this
noise-free log the rigid body's equations give m_v +0.05 %, J +0.02 %, Coulomb +1.4 % and viscous +0.7 %
(what remains is MuJoCo's sideways creep of its wheel contacts, about half a step × v ω)."""

from __future__ import annotations

import pytest

import wmrlab
from tests.identification.test_identify import BASE, PLANT, TRUTH
from tests.logs.bags import run_channels, write_csv
from wmrlab.identification import identify
from wmrlab.logs import read_log

GENTLE = {"kx": 1.0, "ky": 1.0, "kth": 1.0, "k1": 1.0, "k2": 1.0}  # peak torque about 37 N·m


@pytest.fixture(scope="module")
def mujoco_log(tmp_path_factory):
    run = wmrlab.simulate({"controller": "bsc", "gains": GENTLE, "trajectory": {"type": "eight"},
                           "duration": 12.0, "dt": 0.001, "plant": {**PLANT, "engine": "mujoco"}})
    path = tmp_path_factory.mktemp("mujoco") / "log.csv"
    return write_csv(path, run_channels(run, every=10, drop=(3.0, 3.3)))


def test_the_rigid_body_equations_recover_the_truth_within_3_percent_and_friction_within_5(mujoco_log):
    result = identify(read_log(mujoco_log), BASE, "thesis", rigid_body=True)
    for name, truth in TRUTH.items():
        estimate = result.estimate(name)
        tolerance = 0.05 if name in ("coulomb", "viscous") else 0.03
        assert estimate.identified and estimate.value == pytest.approx(truth, rel=tolerance), estimate
    held, base = result.heldout["identified"], result.heldout["base"]
    assert all(held[k] < base[k] for k in ("rms_v", "rms_omega", "rms_pose"))
    assert result.fit["dynamics"] == "rigid body"


def test_the_appendix_equations_miss_it_and_say_what_may_explain_it(mujoco_log):
    result = identify(read_log(mujoco_log), BASE, "thesis")
    assert abs(result.estimate("effective_mass").value / TRUTH["effective_mass"] - 1) > 0.05
    yaw = result.estimate("yaw_inertia")
    assert not yaw.identified and "rigid body" in yaw.note, yaw


def test_identify_rigid_body_says_so_in_the_robot_file(mujoco_log, tmp_path):
    from tests.cli_runner import cli_runner
    from wmrlab.cli.main import app

    out = tmp_path / "robot.toml"
    done = cli_runner().invoke(app, ["identify", str(mujoco_log), "--rigid-body", "-o", str(out)])
    assert done.exit_code == 0, done.output
    assert "(rigid body equations)" in out.read_text()
