"""Timing in fresh interpreters for `wmrlab bench --only cli`: every command is measured, rounds are interleaved
and the best kept, the children's bytecode is cached even where the environment forbids writing it."""

from __future__ import annotations

import subprocess
import sys

import pytest

from wmrlab.perf.cli import command_paths
from wmrlab.perf.fresh_process import Timing, best_of_rounds, child_environment, run_timed
from wmrlab.cli.main import app
from wmrlab.cli.main import command_paths as app_command_paths


def test_every_command_and_sub_command_is_measured():
    paths = command_paths()
    expected = {()} | {(c.name,) for c in app.registered_commands}
    for group in app.registered_groups:
        expected |= {(group.name,)} | {(group.name, c.name) for c in group.typer_instance.registered_commands}
    assert set(paths) == expected and len(paths) == len(expected)
    assert ("export", "tables") in paths and ("db", "upgrade") in paths and ("tune",) in paths
    assert app_command_paths() == paths  # the bench's listing, from a fresh interpreter, is the app's own


def test_children_cache_their_bytecode_where_the_environment_forbids_writing_it(monkeypatch, tmp_path):
    monkeypatch.setenv("PYTHONDONTWRITEBYTECODE", "1")
    monkeypatch.delenv("PYTHONPYCACHEPREFIX", raising=False)
    env, note = child_environment(tmp_path)
    assert "PYTHONDONTWRITEBYTECODE" not in env and env["PYTHONPYCACHEPREFIX"] == str(tmp_path / "bytecode")
    assert "PYTHONDONTWRITEBYTECODE is set here" in note
    module = tmp_path / "probe_module.py"
    module.write_text("VALUE = 1\n")
    done = subprocess.run([sys.executable, "-c", "import probe_module"], cwd=tmp_path, env=env)
    assert done.returncode == 0
    assert list((tmp_path / "bytecode").rglob("probe_module*.pyc"))  # written under the prefix
    assert not (tmp_path / "__pycache__").exists()  # and not beside the source

    monkeypatch.delenv("PYTHONDONTWRITEBYTECODE")
    env, note = child_environment(tmp_path)
    assert "PYTHONPYCACHEPREFIX" not in env and note == "bytecode cached as Python does by default"


def test_rounds_are_interleaved_after_an_untimed_one_and_the_best_is_kept():
    calls = []
    walls = {"a": iter([9.0, 3.0, 1.0, 2.0]), "b": iter([9.0, 5.0, 6.0, 4.0])}

    def measure(key):
        calls.append(key)
        wall = next(walls[key])
        return Timing(wall=wall, cpu=wall / 2)

    best = best_of_rounds({"a": lambda: measure("a"), "b": lambda: measure("b")}, rounds=3)
    assert calls == ["a", "b"] * 4
    assert best == {"a": Timing(1.0, 0.5), "b": Timing(4.0, 2.0)}


def test_a_timed_child_reports_wall_and_cpu_and_a_failing_one_raises_with_its_stderr():
    timing = run_timed([sys.executable, "-c", "sum(range(10**6))"], env=None)
    assert timing.wall > 0 and 0 < timing.cpu
    with pytest.raises(subprocess.CalledProcessError) as failed:
        run_timed([sys.executable, "-c", "import sys; sys.exit('no such thing')"], env=None)
    assert failed.value.returncode == 1 and "no such thing" in failed.value.stderr
