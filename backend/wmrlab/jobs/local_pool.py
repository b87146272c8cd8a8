"""The local executor: a process pool on this machine, rebuilt when one of its processes dies."""

from __future__ import annotations

import multiprocessing
import threading
from concurrent.futures import Future, ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool

from wmrlab.jobs.execution import Invocation, execute, prepare_process
from wmrlab.jobs.executor import Executor


class LocalPoolExecutor(Executor):
    """`workers` processes (forkserver start: children never inherit the server's threads or sockets)."""

    def __init__(self, workers: int, numba_threads: int = 1):
        if workers < 1:
            raise ValueError("workers: at least 1")
        self._workers = workers
        self._threads = numba_threads
        self._lock = threading.Lock()
        self._pool = self._new_pool()

    def warm(self) -> None:
        """Start every process now (each loads the compiled kernels) rather than on the first jobs."""
        with self._lock:
            for _ in range(self._workers):
                self._pool.submit(_ready)

    def _new_pool(self) -> ProcessPoolExecutor:
        methods = multiprocessing.get_all_start_methods()
        context = multiprocessing.get_context("forkserver" if "forkserver" in methods else "spawn")
        if context.get_start_method() == "forkserver":
            context.set_forkserver_preload(["wmrlab.jobs.execution", "wmrlab.jobs.tasks"])
        return ProcessPoolExecutor(self._workers, mp_context=context, initializer=prepare_process,
                                   initargs=(self._threads,))

    @property
    def slots(self) -> int:
        return self._workers

    def submit(self, invocation: Invocation) -> Future:
        with self._lock:
            try:
                return self._pool.submit(execute, invocation)
            except BrokenProcessPool:
                self._replace()
                return self._pool.submit(execute, invocation)

    def is_lost(self, exc: BaseException) -> bool:
        return isinstance(exc, BrokenProcessPool)

    def recover(self) -> None:
        with self._lock:
            if getattr(self._pool, "_broken", False):
                self._replace()

    def _replace(self) -> None:
        self._pool.shutdown(wait=False, cancel_futures=True)
        self._pool = self._new_pool()
        for _ in range(self._workers):
            self._pool.submit(_ready)

    def pids(self) -> list[int]:
        """The current pool processes (tests kill one)."""
        return [p.pid for p in list(getattr(self._pool, "_processes", {}).values())]

    def shutdown(self, wait: bool = True) -> None:
        with self._lock:
            self._pool.shutdown(wait=wait, cancel_futures=True)

    def describe(self) -> str:
        return f"local process pool of {self._workers} ({self._threads} numba thread(s) each)"


def _ready() -> None:
    """A no-op: submitting it makes the pool start a process."""
