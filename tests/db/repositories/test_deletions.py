"""DeletionStore against the tables themselves: after a deletion no row of what it removed is left (events,
generations, series, documents, tags), what it keeps is still there, unlinked, and a refused deletion changes
nothing."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from sqlalchemy import text

from tests.db.repositories.test_run_store import make_run
from wmrlab.db.errors import ConflictError, NotFoundError
from wmrlab.db.job_states import JobKind
from wmrlab.db.repositories import JobStore, RunStore, TuningStore
from wmrlab.db.repositories.deletions import DeletionStore
from wmrlab.tuning.result import GenerationReport


def count(db, table: str, where: str = "1 = 1") -> int:
    with db.engine.connect() as connection:
        return connection.execute(text(f"SELECT COUNT(*) FROM {table} WHERE {where}")).scalar()


def tune_job(db) -> tuple[int, int, list[int]]:
    """A finished tune job with its tuning (two generations) and two runs of it, each tagged and with a series."""
    job, _ = JobStore(db).submit(JobKind.TUNE, {"spec": {"controller": "bsc"}}, finished_result={"run_ids": []})
    tunings, runs = TuningStore(db), RunStore(db)
    with db.write() as session:
        tuning = tunings.start(session, job.id, "bsc", {"objective": "itae"}, seed=1)
        for generation in (0, 1):
            tunings.add_generation(session, tuning, GenerationReport(
                generation=generation, best=1.0, mean=2.0, worst=3.0, best_gains={"kx": 1.0}, evaluations=4,
                elapsed=0.1, eta=None, diverged=0))
        made = [runs.add(session, job.id, replace(make_run(slot, tags=["t"], series=np.arange(12.0).reshape(6, 2)),
                                                  tuning_id=tuning)) for slot in (0, 1)]
    return job.id, tuning, made


def test_deleting_a_job_removes_its_events_and_tuning_and_unlinks_its_runs(db):
    job, tuning, runs = tune_job(db)
    assert count(db, "job_events", f"job_id = {job}") >= 2 and count(db, "tuning_generations") == 2
    plan = DeletionStore(db).delete_job(job)
    assert plan.run_ids == runs
    assert count(db, "jobs", f"id = {job}") == count(db, "job_events", f"job_id = {job}") == 0
    assert count(db, "tunings") == count(db, "tuning_generations") == 0
    assert count(db, "runs", "job_id IS NULL AND tuning_id IS NULL") == 2  # kept, unlinked
    assert count(db, "run_series") == count(db, "run_documents") == count(db, "run_tags") == 2


def test_deleting_a_job_with_its_runs_leaves_no_row_of_them(db):
    job, _, runs = tune_job(db)
    DeletionStore(db).delete_job(job, with_runs=True)
    for table in ("runs", "run_series", "run_documents", "run_tags", "jobs", "job_events", "tunings",
                  "tuning_generations"):
        assert count(db, table) == 0, table


def test_deleting_a_tuning_keeps_its_job(db):
    job, tuning, runs = tune_job(db)
    DeletionStore(db).delete_tuning(tuning)
    assert count(db, "jobs", f"id = {job}") == 1 and count(db, "tunings") == count(db, "tuning_generations") == 0
    assert count(db, "runs", "tuning_id IS NULL") == 2


def test_a_refused_deletion_changes_nothing(db):
    queued, _ = JobStore(db).submit(JobKind.SIMULATE, {"runs": []})
    with pytest.raises(ConflictError, match="cancel job"):
        DeletionStore(db).delete_job(queued.id)
    assert count(db, "jobs", f"id = {queued.id}") == 1
    _, _, runs = tune_job(db)
    with pytest.raises(NotFoundError):
        DeletionStore(db).delete_runs([runs[0], 10**9])
    assert count(db, "runs") == 2 and count(db, "run_series") == 2
