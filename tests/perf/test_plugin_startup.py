"""`wmrlab bench --only cli`'s plug-in start-up figure: fresh processes with the example plug-in installed as an
editable install leaves it (each child exits non-zero unless the plug-in is registered, or absent without it),
and nothing left behind."""

from __future__ import annotations

import glob
import os
import tempfile

from wmrlab.core.specialise import kernel_directory
from wmrlab.perf import plugin_startup
from wmrlab.perf.fresh_process import child_environment


def test_the_figure_compares_the_plugin_installed_with_the_same_process_without_it():
    left = os.path.join(tempfile.gettempdir(), "wmrlab-bench-plugin-*")
    before = set(glob.glob(left))
    env, bytecode = child_environment(kernel_directory().parent)
    [row] = plugin_startup.figures(env, bytecode, rounds=1)
    assert row["name"].startswith("cli: start-up with one installed plug-in (pd)")
    assert row["value"] > 0 and row["ratio"] == row["value"] / row["baseline"]
    assert "checks it again" in row["note"]
    assert set(glob.glob(left)) == before
