"""A simulate job naming a tuning that finds, when it runs, an identical run stored without a tuning (queued
behind it, so not seen at submission) reuses that run and labels it with the tuning: one run, no custom gains."""

from __future__ import annotations

from tests.reports.stored import _run_queued
from wmrlab.db import Database
from wmrlab.db.job_states import JobKind
from wmrlab.db.migrate import upgrade
from wmrlab.db.repositories import JobStore, RunStore, TuningStore
from wmrlab.jobs.submission import Labels, simulate_payload, simulation_specs, submit, tune_payload, tuning_spec

TUNE = {"controller": "bsc", "population": 4, "generations": 1, "seed": 5,
        "scenario": {"duration": 0.3, "trajectory": {"type": "linear"}}}
CIRCLE = {"duration": 0.3, "trajectory": {"type": "circle"}}


def test_a_run_found_by_the_task_is_labelled_with_the_tuning(tmp_path):
    db = Database(f"sqlite:///{tmp_path / 'wmrlab.sqlite'}")
    upgrade(db)
    jobs, runs = JobStore(db), RunStore(db)
    tune, _ = submit(jobs, runs, JobKind.TUNE, tune_payload(tuning_spec(TUNE, max_work=1e12), Labels()),
                     max_attempts=1)
    _run_queued(db)
    tuning = TuningStore(db).get(jobs.get(tune.id).tuning_id)
    specs = simulation_specs(CIRCLE, ["bsc"], {"bsc": dict(tuning.best_gains)})
    custom, _ = submit(jobs, runs, JobKind.SIMULATE, simulate_payload(specs, Labels()), max_attempts=1)
    tuned, _ = submit(jobs, runs, JobKind.SIMULATE, simulate_payload(specs, Labels(), tuning_id=tuning.id),
                      max_attempts=1)
    assert jobs.get(tuned.id).status.value == "queued"  # nothing stored yet when it was submitted
    _run_queued(db)  # the custom-gains job first (lower id), then the tuned one
    (run_id,) = jobs.get(custom.id).run_ids
    assert jobs.get(tuned.id).run_ids == [run_id] and jobs.get(tuned.id).result["reused_run_ids"] == [run_id]
    assert runs.get(run_id).tuning_id == tuning.id
    db.dispose()
