"""Fair use at the door: who submits (a token's name, or the address without auth), how fast, how much queued.

Each client has a bucket of `submissions_per_minute` submissions refilled at that rate per minute; an empty
bucket, or `max_queued_per_client` jobs of that client still queued, is a 429 with Retry-After; a client whose
runs store `series_quota_bytes` of time series is refused with 507 until it deletes some. The queue cap
is checked again inside the submitting transaction (`JobStore.submit`), so concurrent submissions never pass
it. The address is the peer's own: `X-Forwarded-For` counts only from `--trusted-proxy` addresses (uvicorn's
proxy headers, off without one).
"""

from __future__ import annotations

import math
import threading
import time
from typing import Annotated

from collections.abc import Iterator

from fastapi import Depends, HTTPException, Request

from wmrlab.api.deps import ServicesDep
from wmrlab.db.repositories.jobs import QueueFull
from wmrlab.db.repositories.usage import UsageStore


class SubmissionRate:
    """A token bucket per client (in this server's memory)."""

    def __init__(self, per_minute: int):
        self.capacity = float(per_minute)
        self.rate = per_minute / 60.0
        self._buckets: dict[str, tuple[float, float]] = {}  # client → (tokens, when)
        self._lock = threading.Lock()

    def take(self, client: str) -> float:
        """0 when a submission may go now, else the seconds until one may."""
        now = time.monotonic()
        with self._lock:
            tokens, when = self._buckets.get(client, (self.capacity, now))
            tokens = min(self.capacity, tokens + (now - when) * self.rate)
            if tokens < 1.0:
                self._buckets[client] = (tokens, now)
                return (1.0 - tokens) / self.rate
            self._buckets[client] = (tokens - 1.0, now)
            if len(self._buckets) > 100_000:  # forget idle clients rather than grow without bound
                self._buckets = {client: self._buckets[client]}
            return 0.0


def client_of(request: Request) -> str:
    token = getattr(request.state, "token_name", None)
    if token:
        return f"token:{token}"
    return f"address:{request.client.host if request.client else 'unknown'}"


def admitted_client(request: Request, services: ServicesDep) -> Iterator[str]:
    """The submitting client, once its rate and queue allow one more job; 429 with Retry-After otherwise
    (also when the queue filled meanwhile: the route's submission raises QueueFull)."""
    client = client_of(request)
    settings = services.settings
    wait = request.app.state.submission_rate.take(client)
    if wait > 0:
        raise HTTPException(429, [{"field": "client", "value": client,
                                   "message": f"more than {settings.submissions_per_minute} submissions a minute "
                                              f"(WMRLAB_SUBMISSIONS_PER_MINUTE); retry in {wait:.1f} s"}],
                            headers={"Retry-After": str(max(1, math.ceil(wait)))})
    queued = services.jobs.queued_for(client)
    if queued >= settings.max_queued_per_client:
        raise _queue_full(QueueFull(client, queued, settings.max_queued_per_client))
    used = UsageStore(services.db).of(client).series_bytes
    if used >= settings.series_quota_bytes:
        raise HTTPException(507, [{"field": "client", "value": client,
                                   "message": f"this client's runs store {used:,} bytes of time series, its quota "
                                              f"is {settings.series_quota_bytes:,} (WMRLAB_SERIES_QUOTA_BYTES); "
                                              "delete runs to submit more"}])
    try:
        yield client
    except QueueFull as exc:
        raise _queue_full(exc) from None


def _queue_full(exc: QueueFull) -> HTTPException:
    return HTTPException(429, [{"field": "client", "value": exc.client, "message": str(exc)}],
                         headers={"Retry-After": "10"})


ClientDep = Annotated[str, Depends(admitted_client)]
