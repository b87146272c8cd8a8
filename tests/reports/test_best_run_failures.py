"""A diverged or lost run is never ranked best, however low its numbers (they stop where it stopped)."""

from __future__ import annotations

from datetime import datetime, timezone

from wmrlab.core.limits import LOST_TRACKING_EPOSE
from wmrlab.db.records import RunRecord
from wmrlab.reports.best_run import compare


def record(run_id: int, rms_epose: float, diverged: bool = False, final_epose: float = 0.01) -> RunRecord:
    return RunRecord(id=run_id, job_id=None, tuning_id=None, scenario_id=1, scenario_hash="s",
                     content_hash=f"c{run_id}", name=None, notes=None, tags=[], controller="bsc",
                     trajectory="linear", initial_pose=[0, 0, 0],
                     disturbance_amplitude=0.0, duration=1.0, dt=0.001, gains={},
                     metrics={"rms_epose": rms_epose, "final_epose": final_epose}, diverged=diverged,
                     diverged_at=0.3 if diverged else None, samples=300 if diverged else 1001,
                     created_at=datetime.now(timezone.utc))


def test_the_lowest_value_of_a_diverged_or_lost_run_is_passed_over():
    tracked = record(1, 0.2)
    diverged = record(2, 0.05, diverged=True)
    lost = record(3, 0.1, final_epose=2 * LOST_TRACKING_EPOSE)
    table = compare([diverged, lost, tracked], ["rms_epose"])
    assert table.best["rms_epose"] == 1
    assert table.improvement["rms_epose"] == {}  # nothing ranked is beaten by the best


def test_when_every_run_failed_none_is_best():
    table = compare([record(2, 0.05, diverged=True), record(3, 0.1, final_epose=1.0)], ["rms_epose"])
    assert table.best["rms_epose"] is None
