"""`wmrlab bench --only deploy` measures what it names: the runtime's step, the C export's step (compiled with
the system compiler) and a Python-level controller's run beside the compiled one, each a positive figure."""

from __future__ import annotations

import math

from tests.runtime.c_compiler import compiler
from wmrlab.core import controllers
from wmrlab.perf import deploy


def test_the_figures_are_measured_and_leave_the_registry_as_it_was():
    compiler()  # the C figure needs one (skipped without, outside CI)
    before = controllers.names()
    figures = {f["name"]: f for f in deploy.figures(quick=True)}
    assert controllers.names() == before
    step, c_step, run = figures.values()
    assert step["unit"] == c_step["unit"] == "ns" and run["unit"] == "s"
    for figure in (step, c_step, run):
        assert math.isfinite(figure["value"]) and figure["value"] > 0, figure
    assert step["baseline"] == c_step["value"] and run["baseline"] > 0
    assert "C loop" in c_step["note"]
