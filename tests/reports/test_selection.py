"""Parsing selections (the database side is exercised in tests/cli/test_export.py and tests/api)."""

from __future__ import annotations

import pytest

from wmrlab.errors import SpecError
from wmrlab.reports import ComparedRun
from wmrlab.reports.comparison import run_labels
from wmrlab.records.selection import RunSelection, SelectionError, parse_run_ids


def test_run_ids_keep_order_and_drop_repeats():
    assert parse_run_ids(" 3, 1,2 ,3") == (3, 1, 2)
    assert parse_run_ids(None) == () and parse_run_ids("  ") == ()


@pytest.mark.parametrize("bad", ["1,,2", "a", "0", "-1", "1.5", "٣", "9" * 20000, str(2**62 + 1)])
def test_bad_run_ids_name_the_field(bad):
    with pytest.raises(SpecError, match="runs: got .*allowed: positive run ids"):
        parse_run_ids(bad)


def test_a_selection_error_without_a_value_says_only_what_to_do():
    assert str(SelectionError("selection", None, "name runs")) == "selection: name runs"
    assert str(SelectionError("tag", "x", "no stored run matches")) == "tag: got 'x'; no stored run matches"
    assert RunSelection().empty and RunSelection(tag="a").describe() == "tag 'a'"


def test_runs_sharing_a_name_are_told_apart_by_controller_then_by_id():
    runs = [ComparedRun(1, "bsc_npid", {}, name="eight"), ComparedRun(2, "bsc", {}, name="eight"),
            ComparedRun(3, "bsc", {}, name="eight"), ComparedRun(4, "bsc", {}), ComparedRun(5, "bsc_pid", {})]
    assert run_labels(runs) == ["eight (BSC+NPID)", "eight (BSC) (#2)", "eight (BSC) (#3)", "BSC", "BSC+PID"]
    assert run_labels(runs, "controller") == ["BSC+NPID", "BSC (#2)", "BSC (#3)", "BSC (#4)", "BSC+PID"]
