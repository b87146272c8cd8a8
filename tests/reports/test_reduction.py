"""The reduction row against the thesis's printed Tables 5.10–5.15, and the definition's invariants."""

from __future__ import annotations

import math

import pytest
from hypothesis import given
from hypothesis import strategies as st

from wmrlab.reports import comparison_table, reduction, render


@pytest.mark.parametrize("table", ["5.10", "5.11", "5.12", "5.13", "5.14", "5.15"])
def test_reduction_row_matches_the_thesis_from_its_printed_values(table, thesis_comparisons):
    _, npid, other, printed = thesis_comparisons[table]
    for a, b, (value, decimals, more) in zip(npid, other, printed):
        ours = reduction(a, b)
        assert (ours < 0) == more
        # the thesis rounds (or truncates) at the digits it prints, from printed or stored values
        assert abs(abs(ours) - value) <= 0.5 * 10.0 ** -decimals + 0.011, (a, b, value, ours)


def test_markdown_reduction_row_reads_like_the_thesis(thesis_pair):
    text = render(comparison_table(thesis_pair("5.10")), "markdown")
    last = [line for line in text.splitlines() if line.startswith("|")][-1]
    assert last == "| reduced by % (BSC+NPID over BSC) | 11.11 % | 84.21 % | 7.99 % more | 74.36 % |"
    assert text.strip().splitlines()[-1].startswith("Definitions: RMS e_x (m): √(mean e_x²)")


positive = st.floats(min_value=1e-9, max_value=1e6, allow_nan=False, allow_infinity=False)


@given(positive, positive)
def test_reduction_is_antisymmetric_bounded_and_relative_to_the_worse_value(a, b):
    r = reduction(a, b)
    assert r == pytest.approx(-reduction(b, a), abs=1e-9)
    assert -100.0 <= r <= 100.0
    assert r == pytest.approx(100.0 * (max(a, b) - min(a, b)) / max(a, b) * (1 if a <= b else -1), rel=1e-12)


def test_reduction_of_equal_zero_and_missing_values():
    assert reduction(0.0, 0.0) == 0.0
    assert reduction(0.0, 2.0) == 100.0
    assert reduction(2.0, 2.0) == 0.0
    assert reduction(None, 1.0) is None
    assert reduction(1.0, math.nan) is None
    assert reduction(math.inf, 1.0) is None


@pytest.mark.parametrize("npid, other, printed", [
    (0.0152, 0.0341, 55.43),  # 5.3.1, linear: peak e_pose, BSC+NPID against BSC
    (0.2, 0.7349, 72.79),  # 5.3.1, linear: settling time
    (0.0111, 0.0634, 82.49),  # 5.3.1, eight shape: peak e_pose
    (0.2, 0.6, 66.67),  # 5.3.2, linear: settling time against BSC+PID
    (0.0152, 0.0168, 9.52),  # 5.3.2, linear: peak e_pose against BSC+PID
])
def test_reduction_of_other_metrics_matches_the_thesis_text(npid, other, printed):
    assert round(reduction(npid, other), 2) == printed


def test_time_of_peak_and_settling_are_not_ranked_and_itae_across_durations_warns():
    from wmrlab.reports import ComparedRun

    runs = [ComparedRun(id=1, controller="bsc", metrics={"itae": 1.0, "settling_time": 0.5, "peak_epose_time": 0.1},
                       scenario={"duration": 10.0}),
            ComparedRun(id=2, controller="bsc_npid", metrics={"itae": 2.0, "settling_time": 0.9, "peak_epose_time": 0.2},
                       scenario={"duration": 20.0})]
    table = comparison_table(runs, "itae,settling_time,peak_epose_time")
    assert [c.best for c in table.columns[1:]] == ["min", None, None]
    reduction_row = [r for r in table.rows if r.kind == "reduction"][0]
    assert reduction_row.cells[1] == 50.0 and reduction_row.cells[2:] == (None, None)
    assert any("different durations (10 s, 20 s)" in note for note in table.notes)
    same = [ComparedRun(id=r.id, controller=r.controller, metrics=r.metrics, scenario={"duration": 10.0}) for r in runs]
    assert not any("durations" in note for note in comparison_table(same, "itae").notes)
