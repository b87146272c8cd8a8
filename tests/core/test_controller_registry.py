"""The controller registry: lookup, errors that name the allowed controllers, registration, gains types."""

from __future__ import annotations

import pickle
from dataclasses import astuple, fields

import numpy as np
import pytest

from tests import throwaway_controller
from wmrlab.core import SimulationSetup, controllers, simulate
from wmrlab.core.controllers import Controller, Gain
from wmrlab.core.gains import CONTROLLER_LABELS, CONTROLLERS, BSCGains, gain_names, gains_matrix, gains_vector
from wmrlab.errors import SpecError


def test_the_thesis_controllers_come_first_in_the_thesis_order():
    assert controllers.names()[:3] == ("bsc", "bsc_pid", "bsc_npid")
    assert [c.name for c in controllers.thesis()] == list(controllers.names()[:3])
    assert controllers.built_in()[:3] == controllers.thesis()
    assert dict(list(CONTROLLER_LABELS.items())[:3]) == {"bsc": "BSC", "bsc_pid": "BSC+PID", "bsc_npid": "BSC+NPID"}


def test_the_baselines_are_built_ins_after_the_thesis_controllers():
    built_in = [c.name for c in controllers.built_in()]
    assert built_in == list(controllers.names()[:len(built_in)])
    for name in ("feedback_linearization", "linear_feedback", "sliding_mode"):
        assert built_in.index(name) >= 3
    with pytest.raises(SpecError, match="cannot be unregistered"):
        controllers.unregister("sliding_mode")


def test_an_unknown_controller_is_refused_naming_the_field_the_value_and_the_allowed_names():
    with pytest.raises(SpecError) as caught:
        controllers.get("lqr")
    assert (caught.value.field, caught.value.value) == ("controller", "lqr")
    assert str(caught.value) == f"controller: got 'lqr'; allowed: {', '.join(controllers.names())}"
    assert {"bsc", "bsc_npid", "sliding_mode"} <= set(controllers.names())
    with pytest.raises(SpecError, match="controller: got 'lqr'"):
        SimulationSetup("lqr")


def test_every_gain_carries_a_symbol_a_unit_the_thesis_value_and_bounds_containing_the_table_4_1_box():
    for controller in controllers.thesis():
        assert controller.gain_names == gain_names(controller.name)
        for gain in controller.gains:
            assert gain.symbol and gain.unit and gain.description
            assert gain.bounds[0] == 0.0 and gain.bounds[1] in (1.0, 100.0)
        assert astuple(controller.default_gains()) == tuple(g.default for g in controller.gains)


def test_the_gains_types_keep_their_names_fields_and_defaults():
    # Table 5.9
    assert BSCGains() == BSCGains(kx=9.7540, ky=79.0517, kth=24.5095, k1=35.1660, k2=87.0829)
    assert [f.name for f in fields(CONTROLLERS["bsc_npid"])] == list(gain_names("bsc_npid"))
    assert [type(controllers.get(n).default_gains()).__name__ for n in ("bsc", "bsc_pid", "bsc_npid")] == \
        ["BSCGains", "PIDGains", "NPIDGains"]
    with pytest.raises(AttributeError):
        BSCGains().kx = 1.0  # frozen


def test_gains_survive_pickling_through_the_registry():
    gains = controllers.get("bsc_pid").gains_type(kp1=3.0)
    assert pickle.loads(pickle.dumps(gains)) == gains
    with throwaway_controller.registered() as controller:
        mine = controller.gains_type(kx=2.0)
        assert pickle.loads(pickle.dumps(mine)) == mine


def test_a_registered_controller_is_listed_after_the_built_ins_and_gone_when_unregistered():
    with throwaway_controller.registered() as controller:
        assert controllers.names()[-1] == controller.name and controller.name in CONTROLLERS
        assert controllers.get(controller.name) is controller
        with pytest.raises(SpecError, match="already registered"):
            controllers.register(controller)
        assert gains_vector(controller.default_gains()).shape == (controller.gain_width,)
        assert gains_matrix(controller.name, np.ones((2, 4))).shape == (2, controller.gain_width)
    assert controller.name not in controllers.names()
    with pytest.raises(SpecError, match="built-in"):
        controllers.unregister("bsc")


def test_a_controller_definition_is_checked_when_made():
    def law(*args):
        return args

    with pytest.raises(SpecError, match="lower-case Python identifier"):
        Controller("My BSC", "x", "#000", (Gain("k", "k", "1", 1.0, (0.0, 1.0)),), law, ())
    with pytest.raises(SpecError, match="at most 32 characters"):
        Controller("a_very_long_controller_name_beyond_32", "x", "#000", (Gain("k", "k", "1", 1.0, (0.0, 1.0)),), law, ())
    with pytest.raises(SpecError, match="names unique"):
        Controller("mine", "x", "#000", (Gain("k", "k", "1", 1.0, (0.0, 1.0)),) * 2, law, ())
    with pytest.raises(SpecError, match="lo <= hi"):
        Controller("mine", "x", "#000", (Gain("k", "k", "1", 1.0, (2.0, 1.0)),), law, ())
    with pytest.raises(SpecError, match="module-level function"):
        Controller("mine", "x", "#000", (Gain("k", "k", "1", 1.0, (0.0, 1.0)),), law, ())


def test_a_controller_may_refuse_a_setup():
    def refuse(setup):
        if setup.robot.com_offset == 0.0:
            raise SpecError("robot.com_offset", 0.0, "this controller needs d != 0")

    import dataclasses

    picky = dataclasses.replace(throwaway_controller.CONTROLLER, name="picky", validate=refuse)
    controllers.register(picky)
    try:
        from wmrlab.core import RobotParams

        with pytest.raises(SpecError, match="robot.com_offset"):
            SimulationSetup("picky", robot=RobotParams(com_offset=0.0))
        assert simulate(SimulationSetup("picky", duration=0.1)).metrics.samples == 101
    finally:
        controllers.unregister("picky")


def test_a_module_dropped_into_the_package_is_registered_when_the_package_is_imported(tmp_path):
    """A controller is its own module: a copy of the throwaway's, placed in the package, is found without
    touching any other file (checked in a fresh interpreter, so that the package is imported anew)."""
    import shutil
    import subprocess
    import sys
    from pathlib import Path

    import wmrlab

    package = tmp_path / "wmrlab"
    shutil.copytree(Path(wmrlab.__file__).parent, package, ignore=shutil.ignore_patterns("__pycache__"))
    source = Path(throwaway_controller.__file__).read_text().replace("from tests import", "from wmrlab import")
    (package / "core" / "controllers" / "zz_extra.py").write_text(source)
    code = ("from wmrlab.core import controllers, simulate, SimulationSetup; print(controllers.names()); "
            "print(simulate(SimulationSetup('bsc_no_heading', duration=0.5)).metrics.samples)")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600,
                          env={**__import__("os").environ, "PYTHONPATH": str(tmp_path)})
    assert done.returncode == 0, done.stderr
    # after the package's own controllers (zz_extra sorts last); plug-ins, if any are installed, follow
    expected = str(tuple(c.name for c in controllers.built_in()) + ("bsc_no_heading",))
    assert done.stdout.split("\n")[1] == "501"
    assert done.stdout.split("\n")[0].startswith(expected[:-1])


@pytest.mark.parametrize("name", controllers.names())
def test_every_registered_controller_simulates_with_its_default_gains_without_diverging(name):
    result = simulate(SimulationSetup(name, duration=2.0))
    assert not result.metrics.diverged and result.metrics.samples == 2001
    assert np.isfinite(result.series).all() and result.metrics.final_epose < 0.5
