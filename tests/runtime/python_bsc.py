"""A Python-level controller for the tests: BSC's compiled discrete law, stepped from Python through the
stepping runtime, so that its runs must equal the compiled BSC's."""

from __future__ import annotations

from dataclasses import asdict, replace

from wmrlab.core import controllers
from wmrlab.core.controllers.python_law import python_controller
from wmrlab.core.runtime import SteppingController


class SteppedBSC:
    """BSC with the gains of `setup`, through `SteppingController`; records (v_c, ω_c) as `command`."""

    def __init__(self, setup):
        bsc = controllers.get("bsc")
        self.runtime = SteppingController(replace(setup, controller="bsc",
                                                  gains=bsc.gains_type(**asdict(setup.gains))))
        self.calls = 0

    def reset(self) -> None:
        self.runtime.reset()

    def step(self, t, pose, velocity, reference):
        self.calls += 1
        out = self.runtime.step(t, pose, velocity, reference)
        self.command = self.runtime.command
        return out


CONTROLLER = python_controller(name="python_bsc", label="BSC in Python", colour="#333333",
                               gains=controllers.get("bsc").gains, make=SteppedBSC, equations=("eq. 4.36",),
                               description="BSC stepped from Python")
