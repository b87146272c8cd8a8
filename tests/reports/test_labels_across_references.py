"""Runs on different references are labelled by the reference's name, not by the parameters it implies."""

from __future__ import annotations

from tests.reports.test_differences import run
from wmrlab.reports.describe import trajectory_name
from wmrlab.reports.differences import run_labels

EIGHT = {"type": "eight", "ax": 5.0, "ay": 10.0, "tx": 5.0, "ty": 10.0}
LINEAR = {"type": "linear", "vx": 1.0, "vy": 2.0}


def test_the_thesis_comparison_is_labelled_by_controller_and_reference():
    runs = [run(i, c, duration=10.0, trajectory=t) for i, (c, t) in enumerate(
        [(c, t) for t in (LINEAR, EIGHT) for c in ("bsc", "bsc_pid", "bsc_npid")], start=1)]
    eight = trajectory_name("eight")  # the vocabulary's name, "eight-shape"
    assert run_labels(runs) == {1: "BSC · linear", 2: "BSC+PID · linear", 3: "BSC+NPID · linear",
                                4: f"BSC · {eight}", 5: f"BSC+PID · {eight}", 6: f"BSC+NPID · {eight}"}


def test_what_most_runs_share_still_goes_without_saying():
    runs = [run(1, "bsc", duration=10.0, trajectory=LINEAR), run(2, duration=10.0, trajectory=EIGHT),
            run(3, "bsc", duration=10.0, trajectory=EIGHT)]
    assert run_labels(runs) == {1: "BSC · linear", 2: "BSC+NPID", 3: "BSC"}
