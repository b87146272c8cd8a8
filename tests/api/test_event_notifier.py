"""The one notifier behind every /events stream: each stream gets its job's events, in order, once, while the
database is read once per look whatever the number of streams."""

from __future__ import annotations

import asyncio
from concurrent.futures import ThreadPoolExecutor

import pytest

from tests.databases import backend_params, fresh_database
from wmrlab.db import Database
from wmrlab.db.job_states import JobKind
from wmrlab.db.repositories import JobStore
from wmrlab.api.event_notifier import EventNotifier


def run_alone(coroutine):
    """`asyncio.run` in a thread of its own: the test worker's main thread may already run a loop (Playwright's
    sync API runs one for as long as a browser test's session fixture lives)."""
    with ThreadPoolExecutor(1) as thread:
        return thread.submit(asyncio.run, coroutine).result()


@pytest.fixture(params=backend_params())
def jobs(request, tmp_path) -> JobStore:
    with fresh_database(request.param, tmp_path) as url:
        yield JobStore(Database(url))


def claimed_job(jobs: JobStore):
    job, _ = jobs.submit(JobKind.SIMULATE, {"runs": []})
    (claimed,) = jobs.claim("test", 1, lease_seconds=30)
    assert claimed.job.id == job.id
    return claimed.lease


async def collect(subscription, count: int, timeout: float = 10.0) -> list:
    out = []
    while len(out) < count:
        events = await subscription.next(timeout)
        assert events, f"only {len(out)} of {count} events arrived"
        out.extend(events)
    return out


def test_a_hundred_streams_each_get_their_jobs_events_from_one_read_per_look(jobs):
    first, second = claimed_job(jobs), claimed_job(jobs)
    encodings: list[int] = []

    def encode(event) -> bytes:
        encodings.append(event.id)
        return f"{event.id}:{event.data['step']};".encode()

    async def scenario():
        notifier = await EventNotifier(jobs, poll_seconds=0.05, encode=encode).start()
        try:
            await asyncio.sleep(0.2)
            assert notifier.polls == 0  # nobody follows a job: no reads at all
            with (notifier.subscribe(first.job_id, jobs.newest_event_id()) as a,
                  notifier.subscribe(second.job_id, jobs.newest_event_id()) as b):
                many = [notifier.subscribe(first.job_id, a.last) for _ in range(98)]
                followers = [m.__enter__() for m in many]
                for i in range(5):
                    await asyncio.to_thread(jobs.report, first, i / 5, "progress", {"step": i})
                    await asyncio.to_thread(jobs.report, second, i / 5, "progress", {"step": -i})
                got = await asyncio.gather(*(collect(s, 5) for s in [a, b, *followers]))
                sent = {notifier.encoded(events) for events in got[2:]}
                assert sent == {notifier.encoded(got[0])}  # every stream of the job sends the same bytes
                assert notifier.streams == 100
                for m in many:
                    m.__exit__(None, None, None)
            return notifier, got
        finally:
            await notifier.stop()

    notifier, got = run_alone(scenario())
    steps_of_first = [[e.data["step"] for e in events] for events in [got[0], *got[2:]]]
    assert steps_of_first == [[0, 1, 2, 3, 4]] * 99
    assert [e.data["step"] for e in got[1]] == [0, -1, -2, -3, -4]
    assert all(e.job_id == second.job_id for e in got[1])
    # one read per look for all 100 streams: far fewer reads than streams × events
    assert 1 <= notifier.polls < 100, notifier.polls
    assert sorted(encodings) == sorted(e.id for e in got[0])  # each event encoded once for its 99 streams


def test_an_event_found_by_both_the_backlog_and_the_notifier_is_delivered_once(jobs):
    lease = claimed_job(jobs)

    async def scenario():
        notifier = await EventNotifier(jobs, poll_seconds=0.05).start()
        try:
            with notifier.subscribe(lease.job_id, 0) as subscription:
                jobs.report(lease, 0.5, "progress", {"step": 1})
                backlog = subscription.fresh(jobs.events_after(lease.job_id, 0))
                await notifier.poll()  # finds the progress event too
                jobs.report(lease, 0.9, "progress", {"step": 2})
                later = await collect(subscription, 1)
                assert await subscription.next(timeout=0.3) == []
                return backlog, later
        finally:
            await notifier.stop()

    backlog, later = run_alone(scenario())
    assert [e.event for e in backlog] == ["status", "status", "progress"]  # queued, running, progress
    assert [e.data["step"] for e in later] == [2]


def test_a_stream_of_a_busy_job_reads_its_backlog_once_and_the_rest_from_the_notifier(queue_only):
    """A job that has a new event each time its stream reads the backlog: the stream still reads it once."""
    import threading
    import time

    from tests.api.test_jobs_routes import read_events
    from wmrlab.db.job_states import JobStatus

    services = queue_only.app.state.services
    job = queue_only.post("/api/jobs", json={"kind": "simulate", "scenario": {"controller": "bsc"}}).json()
    (claimed,) = services.jobs.claim("test", 1, lease_seconds=60)
    reads: list[int] = []
    events_after = services.jobs.events_after

    def busy_job_read(job_id, after_id=0, limit=200):
        reads.append(job_id)
        page = events_after(job_id, after_id, limit)
        services.jobs.report(claimed.lease, 0.5, "progress", {"read": len(reads)})  # written meanwhile
        return page

    def job_goes_on() -> None:
        for step in range(10):
            time.sleep(0.05)
            services.jobs.report(claimed.lease, step / 10, "progress", {"step": step})
        services.jobs.finish(claimed.lease, JobStatus.SUCCEEDED)

    services.jobs.events_after = busy_job_read
    writer = threading.Thread(target=job_goes_on)
    writer.start()
    try:
        events = read_events(queue_only, f"/api/jobs/{job['id']}/events")
    finally:
        writer.join()
        del services.jobs.events_after
    steps = [e["data"]["step"] for e in events if "step" in e["data"]]
    assert steps == list(range(10)) and events[-1]["event"] == "end"
    assert reads.count(job["id"]) == 1, f"{reads.count(job['id'])} reads of the backlog by one stream"
