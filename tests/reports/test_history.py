"""The tuning history table: one row per generation, the best gains so far, in every format."""

from __future__ import annotations

import csv
import io

import pytest

from wmrlab.errors import SpecError
from wmrlab.reports import history_table, render
from wmrlab.reports.render import TABLE_FORMATS

SUFFIX = {"csv": "csv", "markdown": "md", "latex": "tex", "json": "json"}


def entries() -> list[dict]:
    """GenerationReport.as_dict() records, given out of order."""
    gains = {"kx": 9.754, "ky": 79.0517, "kth": 24.5095, "k1": 35.166, "k2": 87.0829}
    return [
        {"generation": 1, "best": 0.1125, "mean": 0.5, "worst": 3.25, "best_gains": gains, "evaluations": 60,
         "elapsed": 0.25, "eta": None, "diverged": 0},
        {"generation": 0, "best": 0.2, "mean": 1.5, "worst": 1e6, "best_gains": {**gains, "kx": 5.0},
         "evaluations": 30, "elapsed": 0.125, "eta": 1.0, "diverged": 2},
    ]


@pytest.mark.parametrize("fmt", TABLE_FORMATS)
def test_golden(fmt, golden):
    golden(f"history.{SUFFIX[fmt]}", render(history_table(entries(), "bsc", "itae", tuning_id=4), fmt))


def test_rows_are_generations_in_order_with_values_rounded():
    rows = list(csv.DictReader(io.StringIO(render(history_table(entries(), "bsc"), "csv", precision=3))))
    assert [r["generation"] for r in rows] == ["0", "1"]
    assert rows[0]["best ITAE"] == "0.200" and rows[0]["worst ITAE"] == "1000000.000"
    assert rows[0]["Kx"] == "5.000" and rows[1]["Kx"] == "9.754"
    assert rows[0]["diverged"] == "2" and rows[1]["evaluations"] == "60" and rows[1]["elapsed (s)"] == "0.250"


def test_columns_present_in_only_some_entries_are_left_out_and_empty_history_is_an_error():
    partial = entries()
    del partial[0]["evaluations"]
    keys = [c.key for c in history_table(partial, "bsc").columns]
    assert "evaluations" not in keys and "diverged" in keys
    with pytest.raises(SpecError, match="no recorded generation"):
        history_table([], "bsc")
