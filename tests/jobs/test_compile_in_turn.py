"""Jobs side by side compile their loops starting from different controllers, each by a short run."""

from __future__ import annotations

import importlib

from wmrlab.core.setup import SimulationSetup
from wmrlab.core.specialise import compile_in_turn

NAMES = ("bsc", "bsc_pid", "bsc_npid")
simulate_module = importlib.import_module("wmrlab.core.simulate")  # the package's `simulate` is the function


def test_each_start_goes_round_the_setups_from_its_own_controller_with_short_runs(monkeypatch):
    ran = []
    monkeypatch.setattr(simulate_module, "simulate", lambda setup: ran.append((setup.controller, setup.duration)))
    setups = [SimulationSetup(name, duration=10.0) for name in NAMES]
    orders = []
    for start in (1, 2):  # the thesis comparison's two jobs
        ran.clear()
        compile_in_turn(setups, start=start)
        assert all(duration < setups[0].duration for _, duration in ran)
        orders.append([name for name, _ in ran])
    assert orders == [["bsc_pid", "bsc_npid", "bsc"], ["bsc_npid", "bsc", "bsc_pid"]]


def test_a_warm_up_that_fails_is_left_to_the_run_itself(monkeypatch):
    def simulate(setup):
        if setup.controller == "bsc":
            raise ValueError("control: too short")
        ran.append(setup.controller)

    ran = []
    monkeypatch.setattr(simulate_module, "simulate", simulate)
    compile_in_turn([SimulationSetup(name) for name in NAMES])
    assert ran == ["bsc_pid", "bsc_npid"]
