"""Results computed once per key in a separate process: a computation of minutes (numba simulations and GA
tunings) neither blocks the event loop nor holds the server's interpreter lock, and a request for it answers
at once with its state — computing, ready with the value, or failed with the reason (the next request retries).
"""

from __future__ import annotations

import multiprocessing
import os
import threading
from collections.abc import Callable, Hashable
from concurrent.futures import Future, ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass
from typing import Any, Literal

from wmrlab.parent_death import exit_when_orphaned

State = Literal["computing", "ready", "failed"]


@dataclass(frozen=True)
class Outcome:
    state: State
    value: Any = None
    error: str | None = None


class BackgroundResults:
    """One worker process, started on the first request; `compute` must be a module-level function (it is
    pickled by name) and its arguments and result picklable. Computations run one after the other. A worker
    that died (killed, out of memory) fails the computations it held, and the next request starts a new one."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._pool: ProcessPoolExecutor | None = None
        self._futures: dict[Hashable, Future] = {}

    def get(self, key: Hashable, compute: Callable[..., Any], *args: Any) -> Outcome:
        with self._lock:
            future = self._futures.get(key)
            if future is None:
                future = self._futures[key] = self._submit(compute, *args)
            if not future.done():
                return Outcome("computing")
            error = future.exception()
            if error is None:
                return Outcome("ready", future.result())
            del self._futures[key]  # computed afresh on the next request
            return Outcome("failed", error=f"{type(error).__name__}: {error}")

    def _submit(self, compute: Callable[..., Any], *args: Any) -> Future:
        if self._pool is not None and getattr(self._pool, "_broken", False):
            self._stop_pool()  # its worker died: a new one
        if self._pool is None:
            # Spawned: a fresh interpreter shares nothing with the job pool's forkserver (its preloads
            # and its parent-death signal), nor the server's threads and sockets. Started from a
            # request's thread, it watches for its parent's death itself.
            context = multiprocessing.get_context("spawn")
            self._pool = ProcessPoolExecutor(1, mp_context=context, initializer=exit_when_orphaned,
                                             initargs=(os.getpid(),))
        try:
            return self._pool.submit(compute, *args)
        except BrokenProcessPool:  # it died between the check and the submission
            self._stop_pool()
            return self._submit(compute, *args)

    def pids(self) -> list[int]:
        """The worker process, while one runs."""
        return [p.pid for p in (getattr(self._pool, "_processes", None) or {}).values()]

    def _stop_pool(self, wait: float = 0.0) -> None:
        """Kill the worker (a computation of minutes would otherwise hold the server's exit until it ends)."""
        pool, self._pool = self._pool, None
        if pool is None:
            return
        processes = list((getattr(pool, "_processes", None) or {}).values())
        pool.shutdown(wait=False, cancel_futures=True)
        for process in processes:
            try:
                process.kill()
            except (OSError, ValueError):
                pass
        for process in processes if wait else ():
            process.join(wait)

    def close(self) -> None:
        """Stop the worker; computations not finished are abandoned."""
        with self._lock:
            self._stop_pool(wait=2.0)
            self._futures.clear()
