"""`reproduce --realistic`: each run on the machine beside the physical bound of its scenario."""

from __future__ import annotations

from tests.cli_runner import cli_runner

from wmrlab.cli.main import app
from wmrlab.core.gains import gains_dict, thesis_gains
from wmrlab.thesis import realistic


def test_every_machine_run_has_its_bound_and_none_beats_it(monkeypatch):
    result = realistic.reproduce_realistic(rate=50.0, tune=False)
    for row in result.rows:
        assert row.physical_bound is not None and row.physical_bound >= 0.0
        assert row.diverged or row.rms_epose >= row.physical_bound, row
    origin = [r for r in result.rows if r.trajectory == "linear" and r.initial_pose == [0.0, 0.0, 0.0]]
    assert origin and all(abs(r.physical_bound - 0.3043) < 1e-3 for r in origin)
    thesis = {c: gains_dict(thesis_gains(c)) for c in ("bsc", "bsc_pid", "bsc_npid")}
    monkeypatch.setattr(realistic, "tune_for_the_machine", lambda controller, rate: thesis[controller])
    text = cli_runner().invoke(app, ["reproduce", "--realistic", "--rate", "50"]).stdout
    header = next(line for line in text.splitlines() if line.startswith("table "))
    assert header.split().index("bound") == header.split().index("RMS") + 2 and "0.3043" in text
