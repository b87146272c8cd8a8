"""The C export compiled with the system C compiler (C99, strict warnings, libm only) and driven through a
sampled run's measured samples: its outputs equal the run's held commands within 1e-9 relative, for every
built-in controller at delay 0 and 1, and the runtime's wheel-speed setpoints likewise."""

from __future__ import annotations

import re

import numpy as np
import pytest

from tests.runtime.c_compiler import CController, compile_library, undefined_symbols
from tests.runtime.test_stepping import replay, sampled_setup
from wmrlab.core import controllers
from wmrlab.core.runtime import SteppingController
from wmrlab.deploy.c_export import export_c
from wmrlab.core.simulate import reference_table
from wmrlab.errors import SpecError

LIBM = {"cos", "sin", "tan", "sqrt", "exp", "log", "tanh", "atan2", "floor", "fabs", "copysign", "hypot", "atan",
        "acos", "asin", "cosh", "sinh", "ceil", "pow", "sincos"}  # sincos: gcc joins cos and sin


def exported(tmp_path, setup, output="torque"):
    files = export_c(SteppingController(setup, output=output)).files()
    for name, text in files.items():
        (tmp_path / name).write_text(text)
    return CController(compile_library(tmp_path)), files


def replay_c(law, setup, run):
    per_sample = setup.control.steps_per_sample(setup.dt)
    ref = reference_table(setup.trajectory, setup.dt, setup.steps)
    law.reset()
    return np.array([law.step(run["t"][k], (run["x"][k], run["y"][k], run["theta"][k]),
                              (run["v_m"][k], run["omega_m"][k]), ref[2 * k])
                     for k in range(0, len(run.series), per_sample)])


@pytest.mark.parametrize("delay", [0, 1])
@pytest.mark.parametrize("name", [c.name for c in controllers.built_in() if c.compiled])  # no C of NMPC
def test_compiled_c_gives_the_runs_held_commands(tmp_path, name, delay):
    setup = sampled_setup(name, delay)
    _, held, run = replay(setup)
    law, _ = exported(tmp_path, setup)
    out = replay_c(law, setup, run)[:len(held)]
    assert len(held) >= 140
    np.testing.assert_allclose(out, held, rtol=1e-9, atol=1e-9 * np.abs(held).max())


@pytest.mark.parametrize("name", [c.name for c in controllers.built_in() if c.compiled])  # no C of NMPC
def test_wheel_speed_export_matches_the_runtime(tmp_path, name):
    setup = sampled_setup(name, 0)
    expected, _, run = replay(setup, output="wheel_speed")
    law, files = exported(tmp_path, setup, output="wheel_speed")
    np.testing.assert_allclose(replay_c(law, setup, run), expected, rtol=1e-9, atol=1e-12)
    assert "wheel-speed setpoints" in files["wmr_controller.h"]


def test_the_export_needs_libm_only_and_names_its_constants(tmp_path):
    setup = sampled_setup("bsc_npid", 1)
    _, files = exported(tmp_path, setup)
    assert undefined_symbols(tmp_path) <= LIBM
    header, source = files["wmr_controller.h"], files["wmr_controller.c"]
    assert not re.search(r"\b(malloc|calloc|realloc|free|static double [a-z_]+\[)", source)
    defines = dict(re.findall(r"#define (WMR_\w+) (\S+)", header))
    assert float(defines["WMR_GAIN_KP1"]) == setup.gains.kp1 and float(defines["WMR_PERIOD"]) == 1 / 250
    assert float(defines["WMR_MASS"]) == setup.robot.mass and float(defines["WMR_TORQUE_LIMIT"]) == 1000.0
    assert "controller bsc_npid" in header.splitlines()[0] and "wmr_controller_size(void)" in header


def test_a_python_level_controller_has_no_c_export():
    from tests.runtime import python_bsc
    from wmrlab.core.setup import SimulationSetup

    controllers.register(python_bsc.CONTROLLER)
    try:
        with pytest.raises(SpecError, match="outside the compiled loop: no C export"):
            export_c(SteppingController(SimulationSetup("python_bsc")))
    finally:
        controllers.unregister("python_bsc")
