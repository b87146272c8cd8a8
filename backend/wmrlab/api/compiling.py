"""Which running jobs are waiting for a loop to compile, from their `compiling` and `compiled` events.

A job's pool process records `compiling` when a loop it needs is not in the on-disk cache yet (the first run
on a machine) and `compiled` when it is (wmrlab.jobs.compile_watch). A job is compiling while its latest such
event, or status change, is a `compiling` one; an attempt killed mid-compile is followed by a status change.
"""

from __future__ import annotations

from collections.abc import Sequence
from datetime import datetime, timezone

from sqlalchemy import select

from wmrlab.api.schemas.jobs import CompilingPublic, JobPublic
from wmrlab.db.engine import Database
from wmrlab.db.models import JobEvent

_WATCHED = ("compiling", "compiled", "status")


def compiling_notes(db: Database, job_ids: Sequence[int]) -> dict[int, CompilingPublic]:
    """The compiling state of each of `job_ids` (running jobs) that is compiling now."""
    if not job_ids:
        return {}
    with db.read() as session:
        rows = session.execute(select(JobEvent.job_id, JobEvent.event, JobEvent.data, JobEvent.created_at)
                               .where(JobEvent.job_id.in_(list(job_ids)), JobEvent.event.in_(_WATCHED))
                               .order_by(JobEvent.id)).all()
    latest = {row.job_id: row for row in rows}
    now = datetime.now(timezone.utc)
    notes = {}
    for job_id, row in latest.items():
        if row.event != "compiling":
            continue
        since = row.created_at if row.created_at.tzinfo else row.created_at.replace(tzinfo=timezone.utc)
        notes[job_id] = CompilingPublic(loop=str(row.data.get("loop", "a loop")),
                                        message=str(row.data.get("message", "compiling")), since=since,
                                        elapsed_seconds=round(max(0.0, (now - since).total_seconds()), 1))
    return notes


def with_compiling(db: Database, jobs: list[JobPublic]) -> list[JobPublic]:
    """`jobs` with `compiling` set on those waiting for a loop to compile."""
    notes = compiling_notes(db, [job.id for job in jobs if job.status == "running"])
    return [job.model_copy(update={"compiling": notes[job.id]}) if job.id in notes else job for job in jobs]
