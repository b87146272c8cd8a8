"""The firmware loop of docs/pages/how-to/deploy.md, compiled with a C export and driven through a sampled run's
measured samples by stubs of the board's parts: it writes the commands the run held."""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

import numpy as np

from tests.runtime.c_compiler import FLAGS, compiler
from tests.runtime.test_stepping import sampled_setup
from wmrlab.core.runtime import SteppingController
from wmrlab.core.simulate import reference_table, simulate
from wmrlab.deploy.c_export import export_c

PAGE = Path(__file__).resolve().parents[2] / "docs" / "pages" / "how-to" / "deploy.md"

# The board's parts for the test: samples from stdin, commands to stdout.
BOARD = r"""
#include <stdio.h>
#include <stdlib.h>
void setup(void);
void loop(void);
void wait_for_tick(void) {}
void robot_read(double *t, double pose[3], double velocity[2], double reference[7]) {
    int i;
    if (scanf("%lf", t) != 1) exit(0);
    for (i = 0; i < 3; ++i) if (scanf("%lf", &pose[i]) != 1) exit(1);
    for (i = 0; i < 2; ++i) if (scanf("%lf", &velocity[i]) != 1) exit(1);
    for (i = 0; i < 7; ++i) if (scanf("%lf", &reference[i]) != 1) exit(1);
}
void robot_write(double tau_right, double tau_left) { printf("%.17g %.17g\n", tau_right, tau_left); }
int main(void) { setup(); for (;;) loop(); }
"""


def firmware_block() -> str:
    blocks = re.findall(r"^```c\n(.*?)^```", PAGE.read_text(), re.S | re.M)
    firmware = [b for b in blocks if "void loop(void)" in b]
    assert len(firmware) == 1, "the page's firmware example"
    return firmware[0]


def test_the_pages_firmware_loop_writes_the_runs_commands(tmp_path):
    setup = sampled_setup("bsc_npid", 1)
    run = simulate(setup)
    for name, text in export_c(SteppingController(setup)).files().items():
        (tmp_path / name).write_text(text)
    (tmp_path / "firmware.c").write_text(firmware_block())
    (tmp_path / "board.c").write_text(BOARD)
    binary = tmp_path / "firmware"
    subprocess.run([compiler(), *FLAGS, "-o", str(binary), str(tmp_path / "firmware.c"), str(tmp_path / "board.c"),
                    str(tmp_path / "wmr_controller.c"), "-lm"], check=True, capture_output=True, text=True)
    per_sample = setup.control.steps_per_sample(setup.dt)
    ref = reference_table(setup.trajectory, setup.dt, setup.steps)
    rows = np.arange(0, len(run.series), per_sample)
    samples = np.column_stack([run["t"][rows], run["x"][rows], run["y"][rows], run["theta"][rows],
                               run["v_m"][rows], run["omega_m"][rows], ref[2 * rows]])
    stdin = "\n".join(" ".join(repr(float(v)) for v in row) for row in samples) + "\n"
    done = subprocess.run([str(binary)], input=stdin, capture_output=True, text=True, check=True, timeout=60)
    written = np.loadtxt(done.stdout.splitlines())
    held = np.column_stack([run["tau_c_r"][rows[1:]], run["tau_c_l"][rows[1:]]])  # applied one sample later
    assert written.shape == (len(rows), 2)
    np.testing.assert_allclose(written[:len(held)], held, rtol=1e-9, atol=1e-9 * np.abs(held).max())
