"""`wmrlab simulate` on a scenario with `[control] rate` and no dt: the step it chose, used and said; the
refusals."""

from __future__ import annotations

import json
import sys

import numpy as np
import pytest
from tests.cli_runner import cli_runner

from wmrlab.cli.main import app, main

SCENARIO = """
controller = "bsc_npid"
duration = 0.5
{dt}
[trajectory]
type = "linear"
{control}
"""


def _run(tmp_path, control: str, dt: str = "", *options: str):
    path = tmp_path / "rate.toml"
    path.write_text(SCENARIO.format(control=control, dt=dt))
    return cli_runner().invoke(app, ["simulate", str(path), *options])


@pytest.mark.parametrize("rate, dt, steps", [(30, 1 / 1020, 34), (50, 0.001, 20), (7, 1 / 1001, 143)])
def test_the_step_is_chosen_used_and_said(tmp_path, rate, dt, steps):
    result = _run(tmp_path, f"[control]\nrate = {rate}.0", "", "--json")
    assert result.exit_code == 0, result.output
    assert json.loads(result.output)["scenario"]["dt"] == dt
    series = tmp_path / "series.csv"
    assert _run(tmp_path, f"[control]\nrate = {rate}.0", "", "-o", str(series)).exit_code == 0
    t = np.loadtxt(series, delimiter=",", skiprows=1, usecols=0)
    assert np.allclose(np.diff(t), dt, rtol=1e-9, atol=0)  # the series is sampled at the chosen step
    table = _run(tmp_path, f"[control]\nrate = {rate}.0")
    assert table.exit_code == 0, table.output
    assert f"dt = {dt * 1e3:.6g} ms = 1/{steps} of the {rate} Hz control sample period" in table.output


def _refusal(tmp_path, monkeypatch, capsys, control: str, dt: str = "") -> str:
    """The one error line `wmrlab simulate` prints for a refused scenario (exit code 2)."""
    path = tmp_path / "bad.toml"
    path.write_text(SCENARIO.format(control=control, dt=dt))
    monkeypatch.setattr(sys, "argv", ["wmrlab", "simulate", str(path)])
    with pytest.raises(SystemExit) as info:
        main()
    assert info.value.code == 2
    lines = capsys.readouterr().err.splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), lines
    return lines[0]


def test_a_dt_that_does_not_divide_the_period_is_refused_with_the_nearest(tmp_path, monkeypatch, capsys):
    line = _refusal(tmp_path, monkeypatch, capsys, "[control]\nrate = 30.0", "dt = 0.001")
    assert "dt" in line and "0.001" in line and "30 Hz control sample period" in line
    assert "nearest: 0.0010101 s (33 steps) or 0.000980392 s (34 steps)" in line


def test_an_empty_control_table_is_an_error(tmp_path, monkeypatch, capsys):
    line = _refusal(tmp_path, monkeypatch, capsys, "[control]")
    assert "control" in line and "an empty [control] table" in line
