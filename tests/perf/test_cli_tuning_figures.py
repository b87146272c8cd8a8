"""`wmrlab bench --only cli`'s tuning figures: the thesis's GA through `wmrlab tune` handed to a daemon of the
bench's own and in its own process, each against the same tuning in process, and no daemon left behind."""

from __future__ import annotations

import glob

from wmrlab.perf import cli
from wmrlab.perf.fresh_process import child_environment
from wmrlab.core.specialise import kernel_directory


def test_the_tuning_figures_time_both_ways_of_running_the_command_and_stop_their_daemon():
    before = set(glob.glob("/tmp/wmrlab-bench-*"))
    env, bytecode = child_environment(kernel_directory().parent)
    rows = {row["name"]: row for row in cli._tuning_figures(env, bytecode, rounds=1)}
    daemon = rows["cli: thesis GA via wmrlab tune, end to end, handed to a running wmrlab daemon"]
    own = rows["cli: thesis GA via wmrlab tune, end to end, in its own process"]
    floor = next(row for name, row in rows.items() if name.startswith("cli: fresh-process floor"))
    for row in (daemon, own, floor):
        assert row["value"] > 0 and row["ratio"] == row["value"] / row["baseline"]
    assert daemon["baseline"] == own["baseline"] == floor["baseline"]
    assert own["value"] > floor["value"]  # its own process pays the floor, then tunes
    assert set(glob.glob("/tmp/wmrlab-bench-*")) == before
