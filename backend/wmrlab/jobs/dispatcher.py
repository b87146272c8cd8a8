"""The dispatcher: claims queued jobs atomically and runs them on an executor, keeping their leases alive.

Three duties, two threads: the claim loop fills the executor's free slots (woken at once by a submission in
the same process, else polling), and the heartbeat renews the leases of running jobs, ends cancelled
non-cooperative jobs at once and cooperative ones that have not stopped `cancel_grace_seconds` after their cancel
was seen (a pool process still compiling or loading its loops polls nothing), has the executor stop their
execution (freeing the slot), and reaps the expired leases of dispatchers that died. Execution is at least once;
every result write is fenced by the lease, so a second execution never stores a second result.
"""

from __future__ import annotations

import logging
import os
import socket
import threading
import time
import uuid
from concurrent.futures import Future
from dataclasses import dataclass, field

from wmrlab.db.engine import Database
from wmrlab.db.job_states import JobStatus
from wmrlab.db.records import Lease
from wmrlab.db.repositories import JobStore
from wmrlab.jobs.execution import Invocation
from wmrlab.jobs.executor import Executor
from wmrlab.jobs.tasks import TASKS
from wmrlab.settings import Settings

log = logging.getLogger("wmrlab.jobs")


def owner_name() -> str:
    return f"{socket.gethostname()}:{os.getpid()}:{uuid.uuid4().hex[:8]}"


def owner_is_dead(owner: str) -> bool:
    """True for an owner on this host whose process no longer exists (a server or worker that crashed)."""
    host, _, rest = owner.partition(":")
    pid = rest.partition(":")[0]
    if host != socket.gethostname() or not pid.isdigit():
        return False
    try:
        os.kill(int(pid), 0)
    except ProcessLookupError:
        return True
    except PermissionError:
        return False
    return False


@dataclass
class _Running:
    lease: Lease
    kind: str
    future: Future | None = None
    started: float = field(default_factory=time.monotonic)
    cancel_due: float | None = None  # when a cooperative job found cancelled is to be ended unless it stopped


class Dispatcher:
    def __init__(self, db: Database, executor: Executor, settings: Settings, owner: str | None = None):
        self.db = db
        self.jobs = JobStore(db)
        self.executor = executor
        self.settings = settings
        self.owner = owner or owner_name()
        self._running: dict[int, _Running] = {}
        self._lock = threading.Lock()
        self._wake = threading.Event()
        self._beat_now = threading.Event()
        self._stop = threading.Event()
        self._threads: list[threading.Thread] = []
        self.executed = 0

    # -- life cycle ---------------------------------------------------------------------------------------
    def start(self) -> Dispatcher:
        self.executor.warm()
        orphans = self.jobs.requeue_orphans(owner_is_dead)
        if orphans:
            log.warning("requeued jobs of a crashed process on this host: %s", orphans)
        for target, name in ((self._claim_loop, "claim"), (self._heartbeat_loop, "heartbeat")):
            thread = threading.Thread(target=target, name=f"wmrlab-dispatcher-{name}", daemon=True)
            thread.start()
            self._threads.append(thread)
        return self

    def wake(self) -> None:
        """A job was queued: claim now instead of at the next poll."""
        self._wake.set()

    def cancel_requested(self) -> None:
        """A cancel was requested in this process: end the job and free its slot now, not at the next beat."""
        self._beat_now.set()

    def stop(self, grace: float = 5.0) -> None:
        """Stop claiming, let running jobs finish for `grace` seconds, hand the rest back to the queue."""
        self._stop.set()
        self._wake.set()
        self._beat_now.set()
        deadline = time.monotonic() + grace
        while self.busy and time.monotonic() < deadline:
            time.sleep(0.05)
        for thread in self._threads:
            thread.join(timeout=max(1.0, 2 * self.settings.heartbeat_seconds))
        with self._lock:
            left = list(self._running.values())
            self._running.clear()
        for entry in left:
            self.jobs.release(entry.lease)
        self.executor.shutdown(wait=True)

    @property
    def busy(self) -> int:
        with self._lock:
            return len(self._running)

    def idle(self) -> bool:
        """Nothing running here and nothing queued (burst mode ends then)."""
        return (self.busy == 0 and self.jobs.counts().get(JobStatus.QUEUED.value, 0) == 0
                and self.jobs.running_under(self.owner) == 0)

    # -- claiming -----------------------------------------------------------------------------------------
    def _claim_loop(self) -> None:
        while not self._stop.is_set():
            try:
                claimed = self._fill()
            except Exception:  # the database may be briefly unavailable; never let the loop die
                log.exception("claiming jobs failed")
                claimed = 0
            if claimed == 0:
                self._wake.wait(self.settings.poll_seconds)
                self._wake.clear()

    def _fill(self) -> int:
        free = self.executor.slots - self.busy
        if free <= 0:
            return 0
        claimed = self.jobs.claim(self.owner, free, self.settings.lease_seconds)
        for item in claimed:
            self._launch(item.job.kind, item.job.payload, item.lease)
        return len(claimed)

    def _launch(self, kind: str, payload: dict, lease: Lease) -> None:
        if kind not in TASKS:
            self.jobs.finish(lease, JobStatus.FAILED, error=f"kind: unknown task {kind!r}")
            return
        entry = _Running(lease, kind)
        with self._lock:
            self._running[lease.job_id] = entry
        invocation = Invocation(kind, lease, payload, self.db.url, self.settings.sqlite_busy_timeout)
        try:
            entry.future = self.executor.submit(invocation)
        except Exception as exc:
            log.exception("could not start job %s", lease.job_id)
            self._forget(lease.job_id)
            self.jobs.requeue(lease, f"executor refused the job: {exc}")
            return
        entry.future.add_done_callback(lambda future, job_id=lease.job_id: self._finished(job_id, future))

    def _finished(self, job_id: int, future: Future) -> None:
        entry = self._forget(job_id)
        if entry is None:
            return
        self.executed += 1
        exc = future.exception() if not future.cancelled() else None
        try:
            if future.cancelled() or (exc is not None and self.executor.is_lost(exc)):
                reason = "execution lost" + (f" ({type(exc).__name__})" if exc is not None else "")
                if exc is not None and self.executor.lost_by_itself(job_id, future):
                    requeued = self.jobs.requeue(entry.lease, reason)
                else:  # a neighbour's process died and took the pool down: not this job's attempt
                    requeued = self.jobs.release(entry.lease, f"{reason} along with another job's process")
                if requeued:
                    log.warning("job %s: %s; requeued", job_id, reason)
                self.executor.recover()
            elif exc is not None:
                self.jobs.finish(entry.lease, JobStatus.FAILED, error=f"{type(exc).__name__}: {exc}")
        except Exception:
            log.exception("recording the end of job %s failed; its lease will expire", job_id)
        self._wake.set()

    def _forget(self, job_id: int) -> _Running | None:
        with self._lock:
            return self._running.pop(job_id, None)

    def _abort(self, entry: _Running) -> None:
        """Stop the execution of a job whose end is recorded; its entry goes when its future settles."""
        if entry.future is None:
            return
        try:
            if self.executor.abort(entry.lease.job_id, entry.future):
                log.info("job %s: its execution was stopped", entry.lease.job_id)
        except Exception:
            log.exception("stopping the execution of job %s failed", entry.lease.job_id)

    # -- heartbeat, cancellation, reaping -----------------------------------------------------------------
    @staticmethod
    def _cancel_due(entry: _Running, grace: float) -> bool:
        """Whether a job whose cancel was requested is to be ended now: a non-cooperative one at once, a
        cooperative one (which stops by itself, recording how far it got) once its `grace` [s] has passed."""
        if not TASKS[entry.kind].cooperative_cancel:
            return True
        now = time.monotonic()
        if entry.cancel_due is None:
            entry.cancel_due = now + grace
        if now < entry.cancel_due:
            return False
        entry.cancel_due = None  # ended now: the heartbeat no longer hurries for it
        return True

    def _heartbeat_loop(self) -> None:
        while not self._stop.is_set():
            self._beat_now.wait(self._until_next_beat())
            self._beat_now.clear()
            if self._stop.is_set():
                break
            try:
                self.beat()
            except Exception:
                log.exception("heartbeat failed")

    def _until_next_beat(self) -> float:
        """The heartbeat's interval, shorter when a cancelled job's grace ends before it."""
        with self._lock:
            due = [e.cancel_due for e in self._running.values() if e.cancel_due is not None]
        wait = self.settings.heartbeat_seconds
        if due:
            wait = min(wait, min(due) - time.monotonic())
        return max(0.01, wait)

    def beat(self) -> None:
        with self._lock:
            entries = list(self._running.values())
        held, cancel = self.jobs.renew([e.lease for e in entries], self.settings.lease_seconds)
        limit = self.settings.max_job_seconds
        for entry in entries:
            if entry.lease.job_id in held and time.monotonic() - entry.started > limit:
                # failing the job fences out whatever its execution writes later; a tuning stops at its next
                # generation (its lease is gone), a simulation's result is discarded
                if self.jobs.finish(entry.lease, JobStatus.FAILED,
                                    error=f"ran longer than the wall-time limit of {limit:g} s "
                                          "(WMRLAB_MAX_JOB_SECONDS)"):
                    log.warning("job %s: wall-time limit of %g s exceeded; failed", entry.lease.job_id, limit)
                    self._abort(entry)
                continue
            if entry.lease.job_id in cancel and self._cancel_due(entry, self.settings.cancel_grace_seconds):
                # ending the job fences out whatever its execution writes later, and the executor stops the
                # execution so that its slot takes the next job
                if self.jobs.finish(entry.lease, JobStatus.CANCELLED):
                    if TASKS[entry.kind].cooperative_cancel:
                        log.info("job %s: not stopped %g s after its cancel; cancelled", entry.lease.job_id,
                                 self.settings.cancel_grace_seconds)
                    self._abort(entry)
        requeued, failed = self.jobs.reap()
        if requeued or failed:
            log.warning("expired leases: requeued %s, failed %s", requeued, failed)
            self._wake.set()
