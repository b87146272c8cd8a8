"""`wmrlab bench --only cli`'s tuning figures: the thesis's GA through the real `wmrlab tune` command in a fresh
process beside the same tuning in process, and the floor of any fresh process that simulates."""

from __future__ import annotations

import json
import subprocess

from wmrlab.core.specialise import kernel_directory
from wmrlab.perf import cli
from wmrlab.perf.fresh_process import child_environment
from wmrlab.tuning import run_tuning
from wmrlab.tuning.loading import load_tuning_spec
from wmrlab.paths import experiments_dir


def test_the_tuning_figures_time_the_command_and_the_floor_against_the_same_tuning_in_process():
    env, bytecode = child_environment(kernel_directory().parent)
    rows = {row["name"]: row for row in cli._tuning_figures(env, bytecode, rounds=1)}
    command = rows["cli: thesis GA via wmrlab tune, end to end"]
    floor = next(row for name, row in rows.items() if name.startswith("cli: fresh-process floor"))
    for row in (command, floor):
        assert row["value"] > 0 and row["ratio"] == row["value"] / row["baseline"]
    assert command["baseline"] == floor["baseline"]
    assert command["value"] > floor["value"]  # the command pays the floor, then tunes
    assert "target ≤ 2.5x" in command["note"]


def test_the_timed_command_is_the_tuning_it_is_compared_with():
    """The command the figure times prints the same best gains as the tuning run in process."""
    path = experiments_dir() / "tuning" / "bsc_npid.toml"
    env, _ = child_environment(kernel_directory().parent)
    done = subprocess.run(cli._wmrlab("tune", str(path), "--json", "-q"), env=env, capture_output=True, text=True,
                          check=True, timeout=600)
    expected = run_tuning(load_tuning_spec(path))
    assert json.loads(done.stdout)["best_gains"] == expected.best_gains
