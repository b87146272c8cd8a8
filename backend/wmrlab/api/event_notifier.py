"""One change notifier shared by every `/events` stream of the service.

Job events are written by other processes (pool processes, `wmrlab worker`), so the database is polled — but
once per `poll_seconds` for all open streams together: one thread-pool call reads the events written since the
last look for every job someone follows and hands each stream its job's. With no stream open it does not poll.
A stream reads its own backlog once, when it opens (`JobStore.events_after`), then only waits on its queue;
what one look found is sent as one chunk, each event encoded once for all the streams that send it.
The same query serves SQLite and PostgreSQL.
"""

from __future__ import annotations

import asyncio
import logging
from collections.abc import Callable, Iterator
from contextlib import contextmanager

from wmrlab.db.records import EventRecord
from wmrlab.db.repositories import JobStore

log = logging.getLogger("wmrlab.api")

POLL_SECONDS = 0.25
_ENCODED_KEPT = 4096  # events whose encoded form is kept for the streams still to send it


class Subscription:
    """One stream's view: the events of `job_id` after `last`, in id order, as the notifier finds them."""

    def __init__(self, job_id: int, last: int):
        self.job_id = job_id
        self.last = last
        self.queue: asyncio.Queue[list[EventRecord]] = asyncio.Queue()

    def fresh(self, events: list[EventRecord]) -> list[EventRecord]:
        """The events not seen yet (a backlog read and the notifier may both have found one); marks them seen."""
        out = [e for e in events if e.id > self.last]
        if out:
            self.last = out[-1].id
        return out

    async def next(self, timeout: float) -> list[EventRecord]:
        """The unseen events of the notifier's next look that found some (all at once: a stream sends them
        together), or none after `timeout` seconds."""
        try:
            async with asyncio.timeout(timeout):  # no task per wait, unlike wait_for: a hundred streams wait
                while True:
                    fresh = self.fresh(await self.queue.get())
                    if fresh:
                        return fresh
        except TimeoutError:
            return []


class EventNotifier:
    """`encode` turns an event into what a stream sends (Server-Sent Events bytes): done once per event for all
    the streams that send it (`encoded`)."""

    def __init__(self, jobs: JobStore, poll_seconds: float = POLL_SECONDS,
                 encode: Callable[[EventRecord], bytes] | None = None):
        self.jobs = jobs
        self.poll_seconds = poll_seconds
        self._encode = encode
        self._encoded: dict[int, bytes] = {}
        self.polls = 0  # database reads made, for the reliability figures and tests
        self._subscriptions: dict[int, set[Subscription]] = {}
        self._last = 0  # the newest event id looked at
        self._opened: asyncio.Event | None = None
        self._task: asyncio.Task | None = None

    async def start(self) -> EventNotifier:
        self._last = await asyncio.to_thread(self.jobs.newest_event_id)
        self._opened = asyncio.Event()
        self._task = asyncio.create_task(self._run(), name="wmrlab-event-notifier")
        return self

    async def stop(self) -> None:
        if self._task is not None:
            self._task.cancel()
            try:
                await self._task
            except asyncio.CancelledError:
                pass
            self._task = None

    @contextmanager
    def subscribe(self, job_id: int, after: int) -> Iterator[Subscription]:
        """Follow `job_id` from event id `after` on, until the block ends."""
        subscription = Subscription(job_id, after)
        self._subscriptions.setdefault(job_id, set()).add(subscription)
        if self._opened is not None:
            self._opened.set()
        try:
            yield subscription
        finally:
            followers = self._subscriptions.get(job_id)
            if followers is not None:
                followers.discard(subscription)
                if not followers:
                    del self._subscriptions[job_id]

    def encoded(self, events: list[EventRecord]) -> bytes:
        """The events as one chunk to send; each event encoded once whatever the number of streams."""
        out = []
        for event in events:
            data = self._encoded.get(event.id)
            if data is None:
                data = self._encoded[event.id] = self._encode(event)
                if len(self._encoded) > _ENCODED_KEPT:  # the oldest half goes
                    for old in sorted(self._encoded)[:_ENCODED_KEPT // 2]:
                        del self._encoded[old]
            out.append(data)
        return b"".join(out)

    @property
    def streams(self) -> int:
        return sum(len(s) for s in self._subscriptions.values())

    async def _run(self) -> None:
        while True:
            if not self._subscriptions:
                self._opened.clear()
                await self._opened.wait()
            try:
                await self.poll()
            except Exception:  # the database may be briefly unavailable; the streams wait for the next look
                log.exception("reading job events failed")
            await asyncio.sleep(self.poll_seconds)

    async def poll(self) -> None:
        """One look: every event after the last one looked at, of every job followed, to its streams."""
        job_ids = list(self._subscriptions)
        if not job_ids:
            return
        self.polls += 1
        newest, events = await asyncio.to_thread(self.jobs.events_since, self._last, job_ids)
        self._last = max(self._last, newest)
        by_job: dict[int, list[EventRecord]] = {}
        for event in events:
            by_job.setdefault(event.job_id, []).append(event)
        for job_id, batch in by_job.items():
            for subscription in self._subscriptions.get(job_id, ()):
                subscription.queue.put_nowait(batch)
