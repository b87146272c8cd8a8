"""Lost executions, cancellation and fencing, with real pool processes."""

from __future__ import annotations

import os
import signal
import time
from concurrent.futures import Future

import pytest

from wmrlab.db.records import Lease
from wmrlab.jobs.dispatcher import Dispatcher
from wmrlab.jobs.execution import Invocation, execute
from wmrlab.jobs.executor import Executor
from wmrlab.jobs.local_pool import LocalPoolExecutor
from tests.jobs.helpers import small_tuning, submit_simulation, submit_tuning, wait_for


def generations_seen(stores, job_id: int) -> int:
    return sum(e.event == "generation" for e in stores.jobs.events_after(job_id))


def test_a_killed_pool_process_is_replaced_and_its_job_completes_once(stores, settings):
    executor = LocalPoolExecutor(1, 1)
    dispatcher = Dispatcher(stores.db, executor, settings).start()
    try:
        job = submit_tuning(stores, small_tuning(generations=60, duration=2.0, population=20))
        wait_for(stores, job.id, until=lambda j: generations_seen(stores, j.id) >= 2)
        (pid,) = executor.pids()
        os.kill(pid, signal.SIGKILL)
        done = wait_for(stores, job.id, timeout=120)
        assert done.status == "succeeded" and done.attempts == 2, done.error
        assert len(done.run_ids) == 1
        assert stores.runs.list()[1] == 1
        tuning = stores.tunings.get(done.tuning_id)
        assert [g.generation for g in tuning.history] == list(range(61))  # the retry's history, complete
        assert pid not in executor.pids()
        # the rebuilt pool keeps working
        assert wait_for(stores, submit_simulation(stores, {"controller": "bsc"}).id).status == "succeeded"
    finally:
        dispatcher.stop(grace=0)


def test_a_running_tuning_stops_at_its_next_generation_when_cancelled(stores, settings):
    dispatcher = Dispatcher(stores.db, LocalPoolExecutor(1, 1), settings).start()
    try:
        job = submit_tuning(stores, small_tuning(generations=200, duration=1.0, population=10))
        wait_for(stores, job.id, until=lambda j: generations_seen(stores, j.id) >= 2)
        stores.jobs.request_cancel(job.id)
        done = wait_for(stores, job.id, timeout=30)
        assert done.status == "cancelled"
        tuning = stores.tunings.get(done.tuning_id)
        assert tuning.stopped_by == "cancelled" and 2 <= len(tuning.history) < 200
        assert tuning.best_gains is not None and stores.runs.list()[1] == 0
    finally:
        dispatcher.stop(grace=0)


class _Never(Executor):
    """An executor whose executions never report back (a computation that cannot be interrupted)."""

    slots = 1

    def __init__(self):
        self.submitted: list[Invocation] = []

    def submit(self, invocation):
        self.submitted.append(invocation)
        return Future()

    def is_lost(self, exc):
        return False

    def shutdown(self, wait=True):
        pass


def test_a_cancelled_simulation_ends_at_the_heartbeat_and_its_late_result_is_fenced_out(stores, settings):
    executor = _Never()
    dispatcher = Dispatcher(stores.db, executor, settings)
    job = submit_simulation(stores, {"controller": "bsc", "duration": 1.0})
    dispatcher._fill()
    stores.jobs.request_cancel(job.id)
    dispatcher.beat()
    assert stores.jobs.get(job.id).status == "cancelled"
    (invocation,) = executor.submitted
    assert execute(invocation) == "fenced"  # the computation finishing late stores nothing
    assert stores.runs.list()[1] == 0 and stores.jobs.get(job.id).status == "cancelled"


def test_a_cancelled_tuning_that_polls_nothing_is_ended_after_its_grace_and_stores_nothing_more(
        stores, settings, monkeypatch):
    from wmrlab.jobs import dispatcher as dispatching

    clock = [1000.0]
    monkeypatch.setattr(dispatching.time, "monotonic", lambda: clock[0])
    executor = _Never()  # a pool process compiling its loops: it reports nothing and polls nothing
    grace = 1.0
    settings = settings.with_overrides(lease_seconds=30, heartbeat_seconds=5 * grace, cancel_grace_seconds=grace)
    dispatcher = Dispatcher(stores.db, executor, settings)
    job = submit_tuning(stores, small_tuning())
    dispatcher._fill()
    stores.jobs.request_cancel(job.id)
    dispatcher.beat()  # seen: the tuning may still stop by itself, recording how far it got
    assert stores.jobs.get(job.id).status == "running"
    assert dispatcher._until_next_beat() == pytest.approx(grace)  # sooner than the heartbeat's interval
    clock[0] += grace / 2
    dispatcher.beat()
    assert stores.jobs.get(job.id).status == "running"
    clock[0] += grace / 2
    dispatcher.beat()
    assert stores.jobs.get(job.id).status == "cancelled"
    # ended: the heartbeat goes back to its interval although the execution has not settled yet
    assert dispatcher.busy == 1 and dispatcher._until_next_beat() == settings.heartbeat_seconds
    (invocation,) = executor.submitted
    assert execute(invocation) == "fenced"  # the late tuning stores nothing
    assert stores.jobs.get(job.id).status == "cancelled" and stores.runs.list()[1] == 0


def test_an_attempt_whose_lease_was_reclaimed_stores_nothing(stores, settings):
    job = submit_simulation(stores, {"controller": "bsc", "duration": 1.0})
    (first,) = stores.jobs.claim("old", 1, lease_seconds=5)
    stores.jobs.requeue(first.lease, "lost")
    (second,) = stores.jobs.claim("new", 1, lease_seconds=5)
    payload = stores.jobs.get(job.id).payload
    assert execute(Invocation("simulate", first.lease, payload, stores.db.url)) == "fenced"
    assert execute(Invocation("simulate", second.lease, payload, stores.db.url)) == "succeeded"
    assert execute(Invocation("simulate", Lease(job.id, "new", 2), payload, stores.db.url)) == "fenced"
    assert stores.runs.list()[1] == 1


def test_jobs_of_a_dead_process_on_this_host_are_requeued_at_start(stores, settings):
    import socket
    import subprocess
    import sys

    gone = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True, text=True)
    dead_owner = f"{socket.gethostname()}:{int(gone.stdout)}:abcd"
    orphan = submit_simulation(stores, {"controller": "bsc", "duration": 0.5})
    stores.jobs.claim(dead_owner, 1, lease_seconds=3600)
    alive = submit_simulation(stores, {"controller": "bsc", "duration": 0.6})
    stores.jobs.claim(f"{socket.gethostname()}:{os.getpid()}:efgh", 1, lease_seconds=3600)
    elsewhere = submit_simulation(stores, {"controller": "bsc", "duration": 0.7})
    stores.jobs.claim("another-host:1:ijkl", 1, lease_seconds=3600)
    dispatcher = Dispatcher(stores.db, LocalPoolExecutor(1, 1), settings).start()
    try:
        assert wait_for(stores, orphan.id).status == "succeeded"
        assert stores.jobs.get(alive.id).status == "running" and stores.jobs.get(elsewhere.id).status == "running"
    finally:
        dispatcher.stop(grace=0)


def test_a_cancelled_running_simulation_frees_its_pool_process_for_the_next_job_within_seconds(stores, settings):
    executor = LocalPoolExecutor(1, 1)
    dispatcher = Dispatcher(stores.db, executor, settings).start()
    frozen_pids = []
    try:
        assert wait_for(stores, submit_simulation(stores, {"controller": "bsc"}).id, timeout=120).status == "succeeded"
        # six controllers over 1000 s each, one after another in one pool process
        long = submit_simulation(stores, {"controller": "bsc", "duration": 1000.0}, controllers=[
            "bsc", "bsc_pid", "bsc_npid", "sliding_mode", "feedback_linearization", "linear_feedback"])
        following = submit_simulation(stores, {"controller": "bsc", "duration": 1.0, "initial_pose": [0.5, 0, 0]})
        # its first controller done, the process is frozen inside a later one: it cannot reach the check between
        # controllers and end the job by itself, only the dispatcher's kill frees the slot
        wait_for(stores, long.id, timeout=120, until=lambda j: j.progress > 0)
        (busy,) = executor.pids()
        os.kill(busy, signal.SIGSTOP)
        frozen_pids.append(busy)
        frozen = stores.jobs.get(long.id)
        assert frozen.status == "running" and frozen.progress < 1, "the job ended before its process was frozen"
        cancelled_at = time.monotonic()
        stores.jobs.request_cancel(long.id)
        dispatcher.cancel_requested()
        assert wait_for(stores, long.id, timeout=10).status == "cancelled"
        wait_for(stores, following.id, timeout=10, until=lambda j: j.status != "queued")
        freed = time.monotonic() - cancelled_at
        done = wait_for(stores, following.id, timeout=60)
        assert done.status == "succeeded" and done.attempts == 1, done.error
        assert busy not in executor.pids()  # the process computing the cancelled job was stopped
        assert freed < 3.0, f"the next job started {freed:.2f} s after the cancel"
        assert stores.runs.list()[1] == 2  # the warm-up run and the next job's; the cancelled job stored none
    finally:
        for pid in frozen_pids:  # a process left frozen by a failed check would hold up the shutdown
            try:
                os.kill(pid, signal.SIGCONT)
            except ProcessLookupError:
                pass
        dispatcher.stop(grace=0)
