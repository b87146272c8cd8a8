"""Claims take turns across clients: a flood of one client's jobs does not make another's job wait behind it."""

from __future__ import annotations

import pytest
from sqlalchemy import text

from wmrlab.db.repositories import JobStore


def submit(jobs: JobStore, client: str | None, count: int = 1) -> list[int]:
    return [jobs.submit("simulate", {"runs": []}, client=client)[0].id for _ in range(count)]


def test_one_job_of_a_second_client_is_claimed_right_after_the_first_clients_running_one(db):
    jobs = JobStore(db)
    flood = submit(jobs, "address:10.0.0.1", 50)
    (victim,) = submit(jobs, "token:bob")
    (first,) = jobs.claim("w", 1, lease_seconds=60)
    (second,) = jobs.claim("w", 1, lease_seconds=60)
    assert (first.job.id, second.job.id) == (flood[0], victim)
    assert [c.job.id for c in jobs.claim("w", 3, lease_seconds=60)] == flood[1:4]  # then the flood, in order


def test_each_round_takes_one_job_per_client_oldest_first(db):
    jobs = JobStore(db)
    a, b, c = submit(jobs, "a", 3), submit(jobs, "b", 3), submit(jobs, None, 1)
    claimed = [item.job.id for item in jobs.claim("w", 7, lease_seconds=60)]
    assert claimed[:3] == [a[0], b[0], c[0]] and claimed[3:5] == [a[1], b[1]] and claimed[5:] == [a[2], b[2]]
    assert jobs.queued_for("a") == 0 and jobs.claim("w", 1, lease_seconds=60) == []


def test_a_job_held_by_another_transaction_keeps_its_clients_place_in_line(db):
    if db.is_sqlite:
        pytest.skip("SQLite has no row locks: a write transaction holds the whole database")
    jobs = JobStore(db)
    flood = submit(jobs, "a", 3)
    (single,) = submit(jobs, "b")
    with db.engine.connect() as other, other.begin():
        other.execute(text("SELECT id FROM jobs WHERE id = :id FOR UPDATE"), {"id": flood[0]})
        (taken,) = jobs.claim("w", 1, lease_seconds=60)
    assert taken.job.id == single  # a's next job is still behind the held one, not first in line
