"""What plug-in loading remembers between processes (`plugin_cache`): the discovery, read again whenever the
installed distributions or an entry point change, and the verdict of a passed check, run again whenever the
plug-in's code changes; a plug-in's code itself is never remembered, so an edited plug-in runs as it reads."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from importlib.metadata import entry_points
from pathlib import Path

import pytest

from wmrlab.core import SimulationSetup, controllers, simulate
from wmrlab.core.controllers import plugins

MODULE = "wmrlab_cache_probe"
PLUGIN = """
from wmrlab.core.controllers.base import Controller, Gain

def law(t, x, y, th, v, w, c0, c1, c2, c3, xr, yr, thr, vr, wr, vrd, wrd, G, P):
    return {rate} * (vr - v), {rate} * (wr - w), vr, wr, 0.0{extra}

CONTROLLER = Controller(name="cache_probe", label="Probe", colour="#777777",
                        gains=(Gain("k", "k", "1/s", 1.0, (0.0, 2.0)),), law=law, equations=("test",))
"""
WORKS, FIVE_VALUES = ", 0.0, 0.0, 0.0", ""


def _write_plugin(site: Path, rate: float = 10.0, extra: str = WORKS) -> None:
    (site / f"{MODULE}.py").write_text(PLUGIN.format(rate=rate, extra=extra), encoding="utf-8")


def _install(site: Path, distribution: str, target: str) -> Path:
    """A distribution's metadata as pip leaves it: its entry point in the group `wmrlab.controllers`."""
    metadata = site / f"{distribution}-0.1.dist-info"
    metadata.mkdir(exist_ok=True)
    (metadata / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {distribution}\nVersion: 0.1\n")
    (metadata / "entry_points.txt").write_text(f"[{plugins.GROUP}]\nprobe = {target}\n")
    return metadata


@pytest.fixture
def site(tmp_path, monkeypatch):
    """A site directory on sys.path and a cache of the test's own; the probe's module and controller gone
    afterwards."""
    folder = tmp_path / "site"
    folder.mkdir()
    monkeypatch.syspath_prepend(str(folder))
    monkeypatch.setattr(plugins.plugin_cache, "directory", lambda: tmp_path / "cache")
    yield folder
    sys.modules.pop(MODULE, None)
    controllers.unregister("cache_probe")


@pytest.fixture
def counted(monkeypatch):
    """How often entry points are scanned and plug-ins checked."""
    calls = {"scan": 0, "check": 0}
    scan, check = plugins._scan, plugins.check

    def counted_scan():
        calls["scan"] += 1
        return scan()

    def counted_check(controller):
        calls["check"] += 1
        return check(controller)

    monkeypatch.setattr(plugins, "_scan", counted_scan)
    monkeypatch.setattr(plugins, "check", counted_check)
    return calls


def _truth() -> list[tuple[str, str, str]]:
    """What importlib.metadata finds now, uncached."""
    return [(p.name, p.value, plugins.source_of(p)) for p in sorted(entry_points(group=plugins.GROUP),
                                                                     key=lambda p: p.name)]


def _discovered() -> list[tuple[str, str, str]]:
    return [(point.name, point.value, source) for point, source in plugins.discover()]


def test_discovery_is_read_again_only_when_the_installed_distributions_change(site, counted):
    first = _install(site, "wmrlab-probe", f"{MODULE}:CONTROLLER")
    assert _discovered() == _truth() and ("probe", f"{MODULE}:CONTROLLER", "wmrlab-probe 0.1") in _truth()
    assert _discovered() == _truth() and counted["scan"] == 1  # unchanged: remembered
    (first / "entry_points.txt").write_text(f"[{plugins.GROUP}]\nprobe = {MODULE}.elsewhere:CONTROLLER\n")
    assert _discovered() == _truth() and counted["scan"] == 2  # an entry point changed
    _install(site, "wmrlab-other", "other:CONTROLLER")
    assert _discovered() == _truth() and counted["scan"] == 3  # a distribution installed
    shutil.rmtree(first)
    assert _discovered() == _truth() and counted["scan"] == 4  # one removed
    assert "wmrlab-probe 0.1" not in {source for *_, source in _truth()}


def _load(site: Path):
    """load_all as a new process runs it: the plug-in's module imported afresh."""
    sys.modules.pop(MODULE, None)
    controllers.unregister("cache_probe")
    return plugins.load_all(controllers.register)


def test_a_passed_check_is_remembered_for_the_same_code_only(site, counted):
    _install(site, "wmrlab-probe", f"{MODULE}:CONTROLLER")
    _write_plugin(site)
    for expected_checks in (1, 1):  # checked once, then the pass is remembered
        loaded, refused = _load(site)
        assert [c.name for c in loaded] == ["cache_probe"] and refused == []
        assert counted["check"] == expected_checks
    _write_plugin(site, extra=FIVE_VALUES)  # edited: checked again, and refused
    for expected_checks in (2, 3):  # a refusal is never remembered
        loaded, refused = _load(site)
        assert loaded == [] and [r.name for r in refused] == ["probe"]
        assert "returns 5 values; expected 8" in refused[0].reason and counted["check"] == expected_checks


def test_an_unwritable_cache_still_discovers_and_checks(site, counted, monkeypatch, tmp_path):
    blocker = tmp_path / "a-file"
    blocker.write_text("")
    monkeypatch.setattr(plugins.plugin_cache, "directory", lambda: blocker / "cache")
    _install(site, "wmrlab-probe", f"{MODULE}:CONTROLLER")
    _write_plugin(site)
    for round_ in (1, 2):
        loaded, _ = _load(site)
        assert [c.name for c in loaded] == ["cache_probe"]
        assert counted == {"scan": round_, "check": round_}


@pytest.mark.slow
def test_an_edited_plugin_simulates_as_it_now_reads_in_the_next_process(site, tmp_path):
    """The command in fresh processes, with the shared cache: the edit's result, equal to the edited law run
    here, and not the first one's."""
    _install(site, "wmrlab-probe", f"{MODULE}:CONTROLLER")
    scenario = tmp_path / "probe.toml"
    scenario.write_text('controller = "cache_probe"\nduration = 1.0\ninitial_velocity = [0.0, 0.0]\n')
    env = {"PYTHONPATH": f"{site}:{Path(plugins.__file__).parents[3]}"}

    def command() -> dict:
        done = subprocess.run([sys.executable, "-c", "from wmrlab.cli.main import main; main()", "simulate",
                               str(scenario), "--json"], capture_output=True, text=True, timeout=600,
                              env={**os.environ, **env})
        assert done.returncode == 0, done.stderr
        return json.loads(done.stdout)["metrics"]

    _write_plugin(site, rate=10.0)
    before = command()
    _write_plugin(site, rate=2.0)
    after = command()
    loaded, _ = _load(site)  # the edited law, here
    setup = SimulationSetup("cache_probe", duration=1.0, initial_velocity=(0.0, 0.0))
    truth = simulate(setup).metrics.as_dict()
    assert [c.name for c in loaded] == ["cache_probe"]
    assert after == truth and after != before

