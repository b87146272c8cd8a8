"""The plug-in loader: entry points of the group `wmrlab.controllers`, each checked before it is registered."""

from importlib.metadata import EntryPoint

import numpy as np
import pytest

from wmrlab.core import SimulationSetup, controllers, simulate
from wmrlab.core.controllers import plugins

FIXTURES = "tests.core.plugin_fixtures"


def _entry_point(name: str, target: str) -> EntryPoint:
    return EntryPoint(name=name, value=target, group=plugins.GROUP)


@pytest.fixture
def installed(monkeypatch, tmp_path):
    """Pretend these entry points are installed (with a cache of their own); unregister whatever they added
    afterwards."""
    before = set(controllers.names())
    monkeypatch.setattr(plugins.plugin_cache, "directory", lambda: tmp_path / "plugins")

    def install(*points: EntryPoint):
        monkeypatch.setattr(plugins, "entry_points", lambda group: list(points) if group == plugins.GROUP else [])
        monkeypatch.setattr(plugins, "discover", plugins._scan)
        return plugins.load_all(controllers.register)

    yield install
    for name in set(controllers.names()) - before:
        controllers.unregister(name)


def test_a_working_plugin_is_registered_and_simulates(installed):
    loaded, refused = installed(_entry_point("servo", f"{FIXTURES}:GOOD"))
    assert [c.name for c in loaded] == ["unicycle_servo"] and refused == []
    assert controllers.get("unicycle_servo").source == f"{FIXTURES}:GOOD"  # no distribution: its target
    result = simulate(SimulationSetup("unicycle_servo", duration=1.0, initial_velocity=(0.0, 0.0)))
    # the servo alone: v → v_r = √5 with rate K_v = 10
    assert result["v"][-1] == pytest.approx(np.sqrt(5.0), rel=1e-3)


@pytest.mark.parametrize("target, reason", [
    ("no_such_package.module:CONTROLLER", "cannot be imported"),
    (f"{FIXTURES}:NOT_A_CONTROLLER", "not a wmrlab Controller"),
    (f"{FIXTURES}:UNCOMPILABLE", "cannot be compiled"),
    (f"{FIXTURES}:WRONG_SHAPE", "returns 6 values; expected 8"),
    (f"{FIXTURES}:NON_FINITE", "non-finite u_v"),
    (f"{FIXTURES}:CLASHING", "already registered"),
])
def test_a_broken_plugin_is_refused_in_one_line_and_the_others_load(installed, caplog, target, reason):
    loaded, refused = installed(_entry_point("broken", target), _entry_point("servo", f"{FIXTURES}:GOOD"))
    assert [c.name for c in loaded] == ["unicycle_servo"]
    assert len(refused) == 1 and refused[0].name == "broken" and refused[0].source == target
    assert reason in refused[0].reason and "\n" not in refused[0].reason
    lines = [r.getMessage() for r in caplog.records if r.name == "wmrlab.plugins"]
    assert lines == [refused[0].line()] and lines[0].startswith("wmrlab: plug-in controller 'broken' from ")
    assert controllers.names()[:3] == ("bsc", "bsc_pid", "bsc_npid")


def test_check_returns_the_laws_values_at_the_test_state():
    """The check runs the compiled law: its outputs equal the law called as Python at the same state."""
    from tests.core.plugin_fixtures import GOOD, unicycle_law

    G = np.zeros(GOOD.gain_width)
    G[:2] = 10.0
    expected = unicycle_law(*plugins.TEST_STATE, *plugins.TEST_REFERENCE, G, plugins.test_parameters())
    assert plugins.check(GOOD) == pytest.approx(expected, rel=1e-15)
