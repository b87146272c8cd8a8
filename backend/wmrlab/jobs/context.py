"""What a running task may do: report progress, ask whether to stop, and store its results under its lease."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

from sqlalchemy.orm import Session

from wmrlab.db.engine import Database
from wmrlab.db.job_states import JobStatus
from wmrlab.db.records import Lease, NewRun
from wmrlab.db.repositories import JobStore, RunStore, TuningStore


class LeaseLost(Exception):
    """The job is no longer this attempt's (lease expired and reclaimed, or cancelled): stop, store nothing."""


class TaskContext:
    def __init__(self, db: Database, lease: Lease, fan_out=None):
        self.db = db
        self.lease = lease
        # where a tuning's large population batches are evaluated (a cluster's workers); None: in this process
        self.fan_out = fan_out
        self.jobs = JobStore(db)
        self.runs = RunStore(db)
        self.tunings = TuningStore(db)

    @property
    def job_id(self) -> int:
        return self.lease.job_id

    def should_stop(self) -> bool:
        """True once a cancel was requested or the lease is lost."""
        return self.jobs.should_stop(self.lease)

    def report(self, progress: float, event: str | None = None, data: dict[str, Any] | None = None) -> None:
        if not self.jobs.report(self.lease, progress, event, data):
            raise LeaseLost

    def note(self, event: str, data: dict[str, Any]) -> None:
        """Record an event (e.g. `compiling`) without changing the job's progress; LeaseLost once it is gone."""
        with self.db.write() as session:
            job = self.jobs.fenced(session, self.lease)
            if job is None:
                raise LeaseLost
            self.jobs.add_event(session, job, event, data)

    def write(self, action: Callable[[Session], Any]) -> Any:
        """Run `action(session)` in one write transaction, only while the lease holds (else LeaseLost)."""
        with self.db.write() as session:
            if self.jobs.fenced(session, self.lease) is None:
                raise LeaseLost
            return action(session)

    def complete(self, new_runs: Sequence[NewRun], reused: dict[int, int], extra: dict[str, Any] | None = None,
                 status: JobStatus = JobStatus.SUCCEEDED,
                 before: Callable[[Session], None] | None = None, dedupe: bool = True,
                 stored: dict[int, int] | None = None) -> list[int]:
        """Store the runs and finish the job in one fenced transaction; returns the run ids by slot.

        `reused` maps slots to runs stored earlier with the same hash, `stored` to runs this job stored already
        (`store_run`); `before` writes more in the same transaction (a tuning's final state). With `dedupe`, a
        run whose hash another job stored meanwhile (an identical submission computed at the same time) is
        reused too, checked inside this transaction.
        """
        def store(session: Session) -> list[int]:
            if before is not None:
                before(session)
            reused_now = dict(reused)
            for new in new_runs:
                same = self.runs.stored_with_hash(session, new.content_hash) if dedupe else None
                if same is not None:
                    reused_now[new.slot] = same
                    self.runs.link_tuning(session, same, new.tuning_id)
            by_slot = {**(stored or {}), **reused_now}
            for new in new_runs:
                if new.slot not in reused_now:
                    by_slot[new.slot] = self.runs.add(session, self.job_id, new)
            run_ids = [by_slot[slot] for slot in sorted(by_slot)]
            result = {"run_ids": run_ids, "reused_run_ids": [reused_now[s] for s in sorted(reused_now)],
                      **(extra or {})}
            self.jobs.finish(self.lease, status, result=result, session=session)
            return run_ids

        return self.write(store)

    def store_run(self, new: NewRun, dedupe: bool = True) -> tuple[int, bool]:
        """Store one run now, in a fenced transaction of its own, so that its series need not stay in memory
        until the job ends; returns (run id, whether it is another's run with the same hash). A run an earlier
        attempt of this job stored in this slot is that run (attempts compute the same)."""
        def store(session: Session) -> tuple[int, bool]:
            earlier = self.runs.in_slot(session, self.job_id, new.slot)
            if earlier is not None:
                return earlier, False
            same = self.runs.stored_with_hash(session, new.content_hash) if dedupe else None
            if same is not None:
                self.runs.link_tuning(session, same, new.tuning_id)
                return same, True
            return self.runs.add(session, self.job_id, new), False

        return self.write(store)

    def fail(self, error: str) -> bool:
        return self.jobs.finish(self.lease, JobStatus.FAILED, error=error)

    def cancelled(self, extra: dict[str, Any] | None = None) -> bool:
        return self.jobs.finish(self.lease, JobStatus.CANCELLED, result=extra)
