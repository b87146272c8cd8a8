"""Claiming on PostgreSQL: `SELECT … FOR UPDATE SKIP LOCKED` passes over rows another transaction holds."""

from __future__ import annotations

import threading

import pytest
from sqlalchemy import select

from wmrlab.db.models import Job
from wmrlab.db.repositories import JobStore


@pytest.mark.parametrize("backend", ["postgresql"])
def test_a_claim_skips_a_row_locked_by_another_transaction_instead_of_waiting(db):
    jobs = JobStore(db)
    first, second = (jobs.submit("simulate", {"n": i})[0] for i in range(2))
    locked, release = threading.Event(), threading.Event()

    def hold_the_oldest_row():
        with db.write() as session:
            session.scalars(select(Job).where(Job.id == first.id).with_for_update()).one()
            locked.set()
            release.wait(30)

    holder = threading.Thread(target=hold_the_oldest_row)
    holder.start()
    try:
        assert locked.wait(10)
        claimed = jobs.claim("w", limit=2, lease_seconds=30)  # would block here without SKIP LOCKED
        assert [c.job.id for c in claimed] == [second.id]
    finally:
        release.set()
        holder.join()
    assert [c.job.id for c in jobs.claim("w", limit=2, lease_seconds=30)] == [first.id]


@pytest.mark.parametrize("backend", ["postgresql"])
def test_the_claim_statement_asks_for_skip_locked(db):
    statements: list[str] = []
    from sqlalchemy import event

    def record(conn, cursor, statement, *args):
        statements.append(statement)

    event.listen(db.engine, "before_cursor_execute", record)
    try:
        JobStore(db).submit("simulate", {})
        JobStore(db).claim("w", limit=1, lease_seconds=30)
    finally:
        event.remove(db.engine, "before_cursor_execute", record)
    claims = [s for s in statements if s.lstrip().upper().startswith("SELECT") and "FROM jobs" in s
              and "FOR UPDATE" in s]
    assert claims and all("SKIP LOCKED" in s for s in claims), statements
