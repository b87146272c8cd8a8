"""The wheel currents and motor voltages figure draws the runs driven by DC motors only: a run of the realism
layers without motors (sampled control alone) stores zero currents and voltages, which are not drawn, and a
selection without a motor run has no such figure (the compare view and `export figure --kind all` skip it)."""

from __future__ import annotations

import numpy as np
import pytest

from wmrlab.db import Database
from wmrlab.db.job_states import JobKind
from wmrlab.db.migrate import upgrade
from wmrlab.db.repositories import JobStore, RunStore
from wmrlab.db.selection import stored_runs
from wmrlab.records.selection import RunSelection
from wmrlab.reports.figures.catalog import run_figures
from tests.reports.stored import _run_queued
from wmrlab.jobs.submission import Labels, simulate_payload, simulation_specs, submit

SAMPLED = {"duration": 0.3, "trajectory": {"type": "linear"}, "control": {"rate": 100}}
MOTORS = {**SAMPLED, "actuator": {"type": "dc_motor"}}


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    db = Database(f"sqlite:///{tmp_path_factory.mktemp('machine') / 'wmrlab.sqlite'}")
    upgrade(db)
    jobs, store = JobStore(db), RunStore(db)
    ids = [submit(jobs, store, JobKind.SIMULATE, simulate_payload(simulation_specs(s, ["bsc"]), Labels()),
                  max_attempts=1)[0].id for s in (SAMPLED, MOTORS)]
    _run_queued(db)
    (sampled,), (motors,) = (jobs.get(j).result["run_ids"] for j in ids)
    yield db, sampled, motors
    db.dispose()


def test_only_the_run_with_dc_motors_is_drawn(runs):
    db, sampled, motors = runs
    channels, stored = RunStore(db).series(sampled)
    assert "i_r" in channels and not np.any(stored[:, channels.index("i_r")])  # stored, all zero
    figure = run_figures(stored_runs(db, RunSelection(runs=(sampled, motors))), ["machine"])["machine"]
    assert {t["meta"]["run"] for t in figure["data"]} == {motors}
    channels, stored = RunStore(db).series(motors)
    i_r = next(t for t in figure["data"] if t["meta"]["panel"] == "i_r [A]")["y"]
    assert max(map(abs, i_r)) == np.abs(stored[:, channels.index("i_r")]).max() > 0


def test_a_selection_without_motors_has_no_motor_traces(runs):
    db, sampled, _ = runs
    figure = run_figures(stored_runs(db, RunSelection(runs=(sampled,))), ["machine"])["machine"]
    assert figure["data"] == []
