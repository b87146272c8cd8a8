"""The job queue: submission, atomic claiming, leases, fenced completion, cancellation, events.

Every method is one short transaction. Claiming selects `FOR UPDATE SKIP LOCKED` (rendered on PostgreSQL;
on SQLite the write transaction already holds the database's single write lock). A lease is a fencing token:
a write from an attempt whose lease was lost (expired and reclaimed, or the job was cancelled) changes nothing.
"""

from __future__ import annotations

from collections.abc import Callable
from datetime import timedelta
from typing import Any

from sqlalchemy import delete, func, select, text
from sqlalchemy.exc import IntegrityError
from sqlalchemy.orm import Session

from wmrlab.db.engine import Database
from wmrlab.db.errors import ConflictError, NotFoundError
from wmrlab.db.job_states import FINISHED, JOB_KINDS, JobKind, JobStatus
from wmrlab.db.models import Job, JobEvent, utcnow
from wmrlab.db.records import ClaimedJob, EventRecord, JobRecord, Lease


def job_record(job: Job) -> JobRecord:
    return JobRecord(
        id=job.id, kind=job_kind(job.kind), status=JobStatus(job.status), payload=job.payload,
        progress=job.progress, attempts=job.attempts, max_attempts=job.max_attempts,
        cancel_requested=job.cancel_requested,
        error=job.error, result=job.result, lease_owner=job.lease_owner, lease_expires_at=job.lease_expires_at,
        idempotency_key=job.idempotency_key, created_at=job.created_at, started_at=job.started_at,
        finished_at=job.finished_at, updated_at=job.updated_at,
    )


def job_kind(text: str) -> JobKind | str:
    """The stored kind as a JobKind; a kind this wmrlab does not know stays text."""
    return JobKind(text) if text in JOB_KINDS else text


def status_event(job: Job) -> dict[str, Any]:
    data = {"status": job.status, "progress": job.progress, "attempts": job.attempts}
    if job.error:
        data["error"] = job.error
    if job.result:
        data.update(job.result)
    return data


class IdempotencyConflict(ConflictError):
    def __init__(self, key: str):
        super().__init__(f"Idempotency-Key {key!r} was already used with a different request body")


CHECKPOINT = "checkpoint"  # a job's saved progress: an event of its own kind, never streamed to clients


class QueueFull(ConflictError):
    """A client has `cap` jobs queued already (checked inside the submitting transaction)."""

    def __init__(self, client: str, queued: int, cap: int):
        self.client, self.queued, self.cap = client, queued, cap
        super().__init__(f"{queued} jobs of this client are queued already, the most allowed "
                         f"(WMRLAB_MAX_QUEUED_PER_CLIENT = {cap}); wait for some to start")


class JobStore:
    """`max_queued_per_client`: a submission of a client with that many queued jobs raises QueueFull, counted
    and inserted in one transaction serialised per client, so concurrent submissions never exceed it."""

    def __init__(self, db: Database, max_queued_per_client: int | None = None):
        self.db = db
        self.max_queued_per_client = max_queued_per_client

    # -- submission ---------------------------------------------------------------------------------------
    def submit(self, kind: JobKind, payload: dict[str, Any], *, max_attempts: int = 3,
               idempotency_key: str | None = None, request_hash: str | None = None,
               finished_result: dict[str, Any] | None = None, client: str | None = None) -> tuple[JobRecord, bool]:
        """A new queued job (or, with `finished_result`, one already succeeded); returns (job, created).

        With an idempotency key that was seen before, the earlier job is returned and nothing is created.
        """
        if idempotency_key is not None:
            existing = self._by_key(idempotency_key, request_hash)
            if existing is not None:
                return existing, False
        try:
            with self.db.write() as session:
                if client is not None and self.max_queued_per_client is not None and finished_result is None:
                    self._check_queue(session, client, self.max_queued_per_client)
                now = utcnow()
                job = Job(kind=kind, payload=payload, status=JobStatus.QUEUED.value, max_attempts=max_attempts,
                          idempotency_key=idempotency_key, request_hash=request_hash, progress=0.0, client=client,
                          attempts=0, cancel_requested=False, created_at=now, updated_at=now)
                if finished_result is not None:
                    job.status, job.progress, job.result = JobStatus.SUCCEEDED.value, 1.0, finished_result
                    job.started_at = job.finished_at = now
                session.add(job)
                session.flush()
                self.add_event(session, job, "status", status_event(job))
                if finished_result is not None:
                    self.add_event(session, job, "end", status_event(job))
                return job_record(job), True
        except IntegrityError:
            if idempotency_key is None:
                raise
            existing = self._by_key(idempotency_key, request_hash)  # a concurrent request with the same key won
            if existing is None:
                raise
            return existing, False

    def _check_queue(self, session: Session, client: str, cap: int) -> None:
        """QueueFull when `client` has `cap` queued jobs. SQLite's write transaction holds the database's one
        write lock already; PostgreSQL takes a lock per client until the transaction ends."""
        if not self.db.is_sqlite:
            session.execute(text("SELECT pg_advisory_xact_lock(hashtext(:client))"), {"client": client})
        queued = int(session.scalar(select(func.count(Job.id)).where(
            Job.status == JobStatus.QUEUED.value, Job.client == client)) or 0)
        if queued >= cap:
            raise QueueFull(client, queued, cap)

    def _by_key(self, key: str, request_hash: str | None) -> JobRecord | None:
        with self.db.read() as session:
            job = session.scalars(select(Job).where(Job.idempotency_key == key)).one_or_none()
            if job is None:
                return None
            if request_hash is not None and job.request_hash not in (None, request_hash):
                raise IdempotencyConflict(key)
            return job_record(job)

    # -- queries ------------------------------------------------------------------------------------------
    def get(self, job_id: int) -> JobRecord:
        with self.db.read() as session:
            job = session.get(Job, job_id)
            if job is None:
                raise NotFoundError("job", job_id)
            return job_record(job)

    def list(self, *, status: str | None = None, kind: str | None = None, limit: int = 50,
             offset: int = 0) -> tuple[list[JobRecord], int]:
        query = select(Job)
        if status:
            query = query.where(Job.status == status)
        if kind:
            query = query.where(Job.kind == kind)
        with self.db.read() as session:
            total = session.scalar(select(func.count()).select_from(query.subquery()))
            rows = session.scalars(query.order_by(Job.id.desc()).limit(limit).offset(offset)).all()
            return [job_record(j) for j in rows], int(total or 0)

    def counts(self) -> dict[str, int]:
        with self.db.read() as session:
            rows = session.execute(select(Job.status, func.count()).group_by(Job.status)).all()
        return {status: int(n) for status, n in rows}

    def queued_for(self, client: str) -> int:
        with self.db.read() as session:
            return int(session.scalar(select(func.count(Job.id)).where(
                Job.status == JobStatus.QUEUED.value, Job.client == client)) or 0)

    def running_under(self, owner: str) -> int:
        with self.db.read() as session:
            return int(session.scalar(select(func.count(Job.id)).where(
                Job.status == JobStatus.RUNNING.value, Job.lease_owner == owner)) or 0)

    def events_after(self, job_id: int, after_id: int = 0, limit: int = 200) -> list[EventRecord]:
        with self.db.read() as session:
            rows = session.scalars(select(JobEvent).where(JobEvent.job_id == job_id, JobEvent.id > after_id,
                                                          JobEvent.event != CHECKPOINT)
                                   .order_by(JobEvent.id).limit(limit)).all()
            return [EventRecord(e.id, e.job_id, e.event, e.data, e.created_at) for e in rows]

    def newest_event_id(self) -> int:
        with self.db.read() as session:
            return int(session.scalar(select(func.max(JobEvent.id))) or 0)

    def events_since(self, after_id: int, job_ids: list[int], limit: int = 1000) -> tuple[int, list[EventRecord]]:
        """(the newest event id looked at, the events of `job_ids` after `after_id` up to it): one read for every
        stream open, whatever their number (wmrlab.api.event_notifier)."""
        with self.db.read() as session:
            newest = int(session.scalar(select(func.max(JobEvent.id))) or 0)
            rows = session.scalars(select(JobEvent).where(JobEvent.id > after_id, JobEvent.id <= newest,
                                                          JobEvent.job_id.in_(job_ids), JobEvent.event != CHECKPOINT)
                                   .order_by(JobEvent.id).limit(limit)).all()
            if len(rows) == limit:  # the rest at the next look
                newest = rows[-1].id
            return newest, [EventRecord(e.id, e.job_id, e.event, e.data, e.created_at) for e in rows]

    # -- the dispatcher's side ----------------------------------------------------------------------------
    def claim(self, owner: str, limit: int, lease_seconds: float) -> list[ClaimedJob]:
        """Atomically move up to `limit` queued jobs to running under `owner`'s lease, round-robin across
        clients: each client's oldest queued job first (oldest of those first), then each one's next, … — a
        client with a thousand queued jobs does not make another's one job wait behind them."""
        if limit <= 0:
            return []
        with self.db.write() as session:
            now = utcnow()
            claimed: list[ClaimedJob] = []
            for job in self._lock_in_turn(session, limit):
                job.status = JobStatus.RUNNING.value
                job.attempts += 1
                job.lease_owner = owner
                job.lease_expires_at = now + timedelta(seconds=lease_seconds)
                job.started_at = job.started_at or now
                job.error = None
                job.updated_at = now
                self.add_event(session, job, "status", status_event(job))
                claimed.append(ClaimedJob(job_record(job), Lease(job.id, owner, job.attempts)))
            return claimed

    def _lock_in_turn(self, session: Session, limit: int) -> list[Job]:
        """Lock up to `limit` queued jobs in their fair turn. A job another transaction holds (a claimer beside
        this one, a cancel) or has just claimed is passed over and the next in turn is tried, so a claim comes
        back short only when no other queued job is free."""
        locked: list[Job] = []
        passed: set[int] = set()
        while len(locked) < limit:
            ids = self._round_robin(session, limit - len(locked), exclude=passed)
            if not ids:
                break
            jobs = session.scalars(select(Job).where(Job.id.in_(ids), Job.status == JobStatus.QUEUED.value)
                                   .order_by(Job.id).with_for_update(skip_locked=True)).all()
            locked += sorted(jobs, key=lambda job: ids.index(job.id))
            passed.update(ids)
        return locked

    @staticmethod
    def _round_robin(session: Session, limit: int, exclude: set[int] = frozenset()) -> list[int]:
        """Up to `limit` queued ids in fair turns: a client's k-th oldest queued job takes its turn as if it were
        k + (the client's running jobs) in line, ties oldest first; a client flooding the queue waits its turn
        behind another's single job. The `exclude`d ids keep their places in line and are left out of the answer."""
        client = func.coalesce(Job.client, "")
        rank = func.row_number().over(partition_by=client, order_by=Job.id).label("rank")
        ranked = select(Job.id, client.label("client"), rank).where(Job.status == JobStatus.QUEUED.value).subquery()
        running = (select(client.label("client"), func.count(Job.id).label("n"))
                   .where(Job.status == JobStatus.RUNNING.value).group_by(client).subquery())
        turn = ranked.c.rank + func.coalesce(running.c.n, 0)
        wanted = [ranked.c.rank <= limit + len(exclude)] + ([ranked.c.id.not_in(exclude)] if exclude else [])
        rows = session.execute(select(ranked.c.id).select_from(ranked.outerjoin(running, running.c.client ==
                                                                                ranked.c.client))
                               .where(*wanted).order_by(turn, ranked.c.id).limit(limit)).all()
        return [row[0] for row in rows]

    def renew(self, leases: list[Lease], lease_seconds: float) -> tuple[set[int], set[int]]:
        """Extend the leases still held; returns (held job ids, held ids whose cancel was requested)."""
        if not leases:
            return set(), set()
        held, cancel = set(), set()
        with self.db.write() as session:
            expires = utcnow() + timedelta(seconds=lease_seconds)
            for lease in leases:
                job = self.fenced(session, lease)
                if job is None:
                    continue
                job.lease_expires_at = expires
                held.add(job.id)
                if job.cancel_requested:
                    cancel.add(job.id)
        return held, cancel

    def reap(self, lease_grace: float = 0.0) -> tuple[list[int], list[int]]:
        """Requeue running jobs whose lease expired; fail those out of attempts. Returns (requeued, failed)."""
        requeued, failed = [], []
        with self.db.write() as session:
            cutoff = utcnow() - timedelta(seconds=lease_grace)
            jobs = session.scalars(select(Job).where(Job.status == JobStatus.RUNNING.value,
                                                     Job.lease_expires_at < cutoff)
                                   .with_for_update(skip_locked=True)).all()
            for job in jobs:
                reason = f"lease of {job.lease_owner} expired (worker lost) on attempt {job.attempts}"
                (failed if self._retry_or_fail(session, job, reason) else requeued).append(job.id)
        return requeued, failed

    def requeue_orphans(self, is_dead: Callable[[str], bool]) -> list[int]:
        """Requeue running jobs whose lease owner is known to be dead (without waiting for the lease to expire)."""
        requeued = []
        with self.db.write() as session:
            jobs = session.scalars(select(Job).where(Job.status == JobStatus.RUNNING.value)
                                   .with_for_update(skip_locked=True)).all()
            for job in jobs:
                if job.lease_owner and is_dead(job.lease_owner):
                    reason = f"{job.lease_owner} is no longer running (attempt {job.attempts})"
                    if not self._retry_or_fail(session, job, reason):
                        requeued.append(job.id)
        return requeued

    def requeue(self, lease: Lease, reason: str) -> bool:
        """Give a job back to the queue after its execution was lost (fenced); fails it when out of attempts."""
        with self.db.write() as session:
            job = self.fenced(session, lease)
            if job is None:
                return False
            self._retry_or_fail(session, job, reason)
            return True

    def release(self, lease: Lease, reason: str = "released by a stopping worker") -> bool:
        """Hand a job back untouched (a worker shutting down, an execution lost through no fault of its own):
        queued again, the attempt not counted."""
        with self.db.write() as session:
            job = self.fenced(session, lease)
            if job is None:
                return False
            job.attempts -= 1
            self._retry_or_fail(session, job, reason)
            return True

    def _retry_or_fail(self, session: Session, job: Job, reason: str) -> bool:
        """True when the job failed for good."""
        job.lease_owner = job.lease_expires_at = None
        job.updated_at = utcnow()
        if job.cancel_requested:
            self._finalise(session, job, JobStatus.CANCELLED, None)
            return False
        if job.attempts >= job.max_attempts:
            self._finalise(session, job, JobStatus.FAILED, f"{reason}; gave up after {job.attempts} attempts")
            return True
        job.status = JobStatus.QUEUED.value
        job.error = reason
        self.add_event(session, job, "status", status_event(job))
        return False

    def fenced(self, session: Session, lease: Lease) -> Job | None:
        """The job row locked for writing if `lease` still holds it, else None (inside the caller's write)."""
        return session.scalars(select(Job).where(
            Job.id == lease.job_id, Job.lease_owner == lease.owner, Job.attempts == lease.attempt,
            Job.status == JobStatus.RUNNING.value).with_for_update()).one_or_none()

    def report(self, lease: Lease, progress: float, event: str | None = None,
               data: dict[str, Any] | None = None) -> bool:
        """Record progress (and an event) if the lease still holds; False tells the task it lost the job."""
        with self.db.write() as session:
            job = self.fenced(session, lease)
            if job is None:
                return False
            job.progress = max(0.0, min(1.0, progress))
            job.updated_at = utcnow()
            if event:
                self.add_event(session, job, event, data or {})
            return True

    def should_stop(self, lease: Lease) -> bool:
        """True when the job's cancel was requested or the lease no longer holds."""
        with self.db.read() as session:
            row = session.execute(select(Job.cancel_requested).where(
                Job.id == lease.job_id, Job.lease_owner == lease.owner, Job.attempts == lease.attempt,
                Job.status == JobStatus.RUNNING.value)).one_or_none()
        return row is None or bool(row[0])

    def should_yield(self, lease: Lease) -> bool:
        """Whether this running job should hand its worker to another client: its client runs at least two
        more jobs than a client with a queued job, and this is its client's newest running job (so that one
        of them yields at a time). The claim's round-robin then gives the freed worker to the waiting client."""
        client = func.coalesce(Job.client, "")
        with self.db.read() as session:
            mine = session.execute(select(client, Job.id).where(Job.id == lease.job_id)).one_or_none()
            if mine is None:
                return False
            running = dict(session.execute(select(client, func.count(Job.id))
                                           .where(Job.status == JobStatus.RUNNING.value).group_by(client)).all())
            waiting = session.scalars(select(client).where(Job.status == JobStatus.QUEUED.value, client != mine[0])
                                      .distinct()).all()
            if not waiting or running.get(mine[0], 0) < min(running.get(w, 0) for w in waiting) + 2:
                return False
            newest = session.scalar(select(func.max(Job.id)).where(Job.status == JobStatus.RUNNING.value,
                                                                   client == mine[0]))
            return newest == lease.job_id

    def save_checkpoint(self, lease: Lease, data: dict[str, Any], reason: str) -> bool:
        """Store the job's progress (replacing an earlier checkpoint) and hand it back to the queue, the attempt
        not counted, in one fenced transaction; False when the lease was lost."""
        with self.db.write() as session:
            job = self.fenced(session, lease)
            if job is None:
                return False
            session.execute(delete(JobEvent).where(JobEvent.job_id == job.id, JobEvent.event == CHECKPOINT))
            self.add_event(session, job, CHECKPOINT, data)
            job.attempts -= 1
            self._retry_or_fail(session, job, reason)
            return True

    def checkpoint(self, job_id: int) -> dict[str, Any] | None:
        """The progress a yielded attempt of the job saved, if any."""
        with self.db.read() as session:
            return session.scalar(select(JobEvent.data).where(JobEvent.job_id == job_id, JobEvent.event == CHECKPOINT)
                                  .order_by(JobEvent.id.desc()).limit(1))

    def finish(self, lease: Lease, status: JobStatus, *, error: str | None = None,
               result: dict[str, Any] | None = None, session: Session | None = None) -> bool:
        """Move a running job to a final state if `lease` still holds it (in `session` when given)."""
        if session is None:
            with self.db.write() as own:
                return self.finish(lease, status, error=error, result=result, session=own)
        job = self.fenced(session, lease)
        if job is None:
            return False
        if result is not None:
            job.result = result
        self._finalise(session, job, status, error)
        return True

    def _finalise(self, session: Session, job: Job, status: JobStatus, error: str | None) -> None:
        now = utcnow()
        job.status = status.value
        job.error = error
        job.lease_owner = job.lease_expires_at = None
        job.finished_at = job.updated_at = now
        if status is JobStatus.SUCCEEDED:
            job.progress = 1.0
        data = status_event(job)
        self.add_event(session, job, "status", data)
        self.add_event(session, job, "end", data)

    # -- cancellation -------------------------------------------------------------------------------------
    def request_cancel(self, job_id: int) -> JobRecord:
        """Queued: cancelled at once. Running: flagged, stopped by its executor. Finished: ConflictError."""
        with self.db.write() as session:
            job = session.scalars(select(Job).where(Job.id == job_id).with_for_update()).one_or_none()
            if job is None:
                raise NotFoundError("job", job_id)
            if job.status in FINISHED:
                raise ConflictError(f"job {job_id} is {job.status}; only queued or running jobs can be cancelled")
            if job.status == JobStatus.QUEUED.value:
                job.cancel_requested = True
                self._finalise(session, job, JobStatus.CANCELLED, None)
            elif not job.cancel_requested:
                job.cancel_requested = True
                job.updated_at = utcnow()
                self.add_event(session, job, "cancel_requested", status_event(job))
            return job_record(job)

    @staticmethod
    def add_event(session: Session, job: Job, event: str, data: dict[str, Any]) -> None:
        session.add(JobEvent(job_id=job.id, event=event, data=data, created_at=utcnow()))
