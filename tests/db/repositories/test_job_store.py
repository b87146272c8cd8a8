from __future__ import annotations

import threading
import time

import pytest
from sqlalchemy import text

from wmrlab.db.errors import ConflictError, NotFoundError
from wmrlab.db.job_states import JobStatus
from wmrlab.db.records import Lease
from wmrlab.db.repositories import IdempotencyConflict, JobStore


@pytest.fixture
def jobs(db) -> JobStore:
    return JobStore(db)


def test_claim_takes_the_oldest_queued_jobs_and_counts_the_attempt(jobs):
    ids = [jobs.submit("simulate", {"n": i})[0].id for i in range(3)]
    claimed = jobs.claim("w1", limit=2, lease_seconds=30)
    assert [c.job.id for c in claimed] == ids[:2]
    assert all(c.job.status == "running" and c.lease.attempt == 1 for c in claimed)
    assert [c.job.id for c in jobs.claim("w2", limit=5, lease_seconds=30)] == ids[2:]
    assert jobs.claim("w3", limit=5, lease_seconds=30) == []


def test_concurrent_claimers_never_share_a_job(jobs):
    for i in range(60):
        jobs.submit("simulate", {"n": i})
    taken: list[int] = []
    lock = threading.Lock()

    def claimer(owner):
        for _ in range(40):
            got = jobs.claim(owner, limit=2, lease_seconds=30)
            with lock:
                taken.extend(c.job.id for c in got)

    threads = [threading.Thread(target=claimer, args=(f"w{i}",)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert sorted(taken) == sorted(set(taken)) and len(taken) == 60


def test_a_claim_takes_the_next_jobs_when_the_oldest_are_locked_by_another_transaction(jobs, db):
    if db.is_sqlite:
        pytest.skip("SQLite has no row locks: a write transaction holds the whole database")
    ids = [jobs.submit("simulate", {"n": i})[0].id for i in range(4)]
    with db.engine.connect() as other, other.begin():  # e.g. a cancel or another claimer mid-transaction
        other.execute(text("SELECT id FROM jobs WHERE id IN (:a, :b) FOR UPDATE"), {"a": ids[0], "b": ids[1]})
        claimed = jobs.claim("w1", limit=2, lease_seconds=30)
        assert [c.job.id for c in claimed] == ids[2:]
    assert [c.job.id for c in jobs.claim("w2", limit=5, lease_seconds=30)] == ids[:2]


def test_a_lost_lease_fences_out_the_old_attempt(jobs):
    job, _ = jobs.submit("simulate", {})
    first = jobs.claim("w1", 1, lease_seconds=30)[0].lease
    assert jobs.requeue(first, "pool broke")
    second = jobs.claim("w2", 1, lease_seconds=30)[0].lease
    assert second.attempt == 2
    assert not jobs.finish(first, JobStatus.SUCCEEDED, result={"run_ids": [1]})
    assert not jobs.report(first, 0.5)
    assert jobs.should_stop(first) and not jobs.should_stop(second)
    assert jobs.finish(second, JobStatus.SUCCEEDED, result={"run_ids": [2]})
    assert jobs.get(job.id).run_ids == [2]


def test_the_reaper_requeues_expired_leases_then_fails_after_max_attempts(jobs):
    job, _ = jobs.submit("simulate", {}, max_attempts=2)
    jobs.claim("w1", 1, lease_seconds=0.05)
    time.sleep(0.1)
    assert jobs.reap() == ([job.id], [])
    assert jobs.get(job.id).status == "queued"
    jobs.claim("w2", 1, lease_seconds=0.05)
    time.sleep(0.1)
    assert jobs.reap() == ([], [job.id])
    failed = jobs.get(job.id)
    assert failed.status == "failed" and "gave up after 2 attempts" in failed.error


def test_renew_keeps_a_lease_alive_and_reports_cancel_requests(jobs):
    job, _ = jobs.submit("simulate", {})
    lease = jobs.claim("w1", 1, lease_seconds=0.2)[0].lease
    jobs.request_cancel(job.id)
    held, cancel = jobs.renew([lease, Lease(999, "w1", 1)], lease_seconds=30)
    assert held == {job.id} and cancel == {job.id}
    time.sleep(0.25)
    assert jobs.reap() == ([], [])


def test_cancel_queued_running_and_finished(jobs):
    queued, _ = jobs.submit("simulate", {})
    assert jobs.request_cancel(queued.id).status == "cancelled"
    assert jobs.claim("w", 1, 30) == []  # a cancelled job never starts
    running, _ = jobs.submit("simulate", {})
    lease = jobs.claim("w", 1, 30)[0].lease
    flagged = jobs.request_cancel(running.id)
    assert flagged.status == "running" and flagged.cancel_requested
    assert jobs.should_stop(lease)
    assert jobs.finish(lease, JobStatus.CANCELLED)
    with pytest.raises(ConflictError, match="cancelled"):
        jobs.request_cancel(running.id)
    with pytest.raises(NotFoundError):
        jobs.request_cancel(12345)


def test_idempotency_key_returns_the_same_job_and_rejects_another_body(jobs):
    first, created = jobs.submit("simulate", {"a": 1}, idempotency_key="k1", request_hash="h1")
    again, created_again = jobs.submit("simulate", {"a": 1}, idempotency_key="k1", request_hash="h1")
    assert created and not created_again and again.id == first.id
    with pytest.raises(IdempotencyConflict):
        jobs.submit("simulate", {"a": 2}, idempotency_key="k1", request_hash="h2")
    assert jobs.list()[1] == 1


def test_events_are_ordered_and_resumable(jobs):
    job, _ = jobs.submit("simulate", {})
    lease = jobs.claim("w", 1, 30)[0].lease
    jobs.report(lease, 0.5, "progress", {"step": 1})
    jobs.finish(lease, JobStatus.SUCCEEDED, result={"run_ids": [7]})
    events = jobs.events_after(job.id)
    assert [e.event for e in events] == ["status", "status", "progress", "status", "end"]
    assert [e.id for e in jobs.events_after(job.id, events[2].id)] == [e.id for e in events[3:]]
    assert events[-1].data["status"] == "succeeded" and events[-1].data["run_ids"] == [7]
