"""Shared fixtures of the export tests: golden files, a pdflatex compile, the thesis's printed tables."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from tests.reports.latex_compile import compile_latex as compile_latex_in
from wmrlab.reports import ComparedRun

GOLDEN = Path(__file__).parent / "golden"

# Tables 5.10–5.15 as printed: (e_x, e_y, e_θ, e_pose) of BSC+NPID, of the other controller, and the printed
# "reduced in percentage" row as (value, decimals printed, "more"?). Table 5.14 prints e_y = 0.00025 for
# BSC+NPID where Tables 5.6/5.11 print 0.0025 for the same run; its 60.32 % needs 0.0025.
THESIS_COMPARISONS = {
    "5.10": ("bsc", (0.0008, 0.0006, 0.0613, 0.0010), (0.0009, 0.0038, 0.0564, 0.0039),
             ((11.11, 2, False), (84.21, 2, False), (8, 0, True), (74.36, 2, False))),
    "5.11": ("bsc", (0.0002, 0.0025, 0.0799, 0.0025), (0.0021, 0.0075, 0.0648, 0.0078),
             ((90.48, 2, False), (66.67, 2, False), (18.9, 1, True), (67.95, 2, False))),
    "5.12": ("bsc", (0.0328, 0.0264, 0.1048, 0.0422), (0.0552, 0.0391, 0.1126, 0.0677),
             ((40.57, 2, False), (32.48, 2, False), (6.93, 2, False), (37.67, 2, False))),
    "5.13": ("bsc_pid", (0.0008, 0.0006, 0.0613, 0.0010), (0.0012, 0.0016, 0.0564, 0.0019),
             ((33.33, 2, False), (62.5, 1, False), (8, 0, True), (47.36, 2, False))),
    "5.14": ("bsc_pid", (0.0002, 0.0025, 0.0799, 0.0025), (0.0009, 0.0063, 0.0719, 0.0063),
             ((77.78, 2, False), (60.32, 2, False), (10.01, 2, True), (60.32, 2, False))),
    "5.15": ("bsc_pid", (0.0484, 0.0428, 0.0849, 0.0646), (0.0939, 0.0512, 0.0974, 0.1069),
             ((48.45, 2, False), (16.4, 1, False), (12.83, 2, False), (39.57, 2, False))),
}
RMS = ("rms_ex", "rms_ey", "rms_eth", "rms_epose")


@pytest.fixture
def thesis_comparisons() -> dict:
    return THESIS_COMPARISONS


@pytest.fixture
def thesis_pair():
    """The two runs of a printed comparison table, BSC+NPID (id 1) first as in the thesis."""

    def pair(table: str) -> list[ComparedRun]:
        other, npid, rest, _ = THESIS_COMPARISONS[table]
        return [ComparedRun(id=1, controller="bsc_npid", metrics=dict(zip(RMS, npid))),
                ComparedRun(id=2, controller=other, metrics=dict(zip(RMS, rest)))]

    return pair


@pytest.fixture
def golden():
    """Compare text with tests/reports/golden/NAME; WMRLAB_UPDATE_GOLDEN=1 rewrites the file instead."""

    def check(name: str, text: str | bytes) -> None:
        path = GOLDEN / name
        data = text.encode() if isinstance(text, str) else text
        if os.environ.get("WMRLAB_UPDATE_GOLDEN") == "1":
            path.write_bytes(data)
        assert path.is_file(), f"golden file {path} is missing (WMRLAB_UPDATE_GOLDEN=1 writes it)"
        assert data == path.read_bytes(), f"output differs from {path}"

    return check


@pytest.fixture
def compile_latex(tmp_path):
    """Run pdflatex on rendered tables wrapped in a minimal document; returns the log."""
    return lambda body: compile_latex_in(body, tmp_path)
