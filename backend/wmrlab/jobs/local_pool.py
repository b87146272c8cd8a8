"""The local executor: a process pool on this machine, rebuilt when one of its processes dies."""

from __future__ import annotations

import signal
import threading
from concurrent.futures import Future, ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool

from wmrlab.jobs.background_warm import BackgroundWarmer
from wmrlab.jobs.execution import Invocation, execute, prepare_process
from wmrlab.jobs.executor import Executor
from wmrlab.jobs.pool_process import RunningJobs
from wmrlab.parent_death import die_with_parent, pool_context


class LocalPoolExecutor(Executor):
    """`workers` processes (forkserver start: children never inherit the server's threads or sockets); they
    die with the server however it ends (see pool_process). Each job compiles the loops it needs on their
    first call; a background warmer compiles the rest at idle priority (see background_warm)."""

    def __init__(self, workers: int, numba_threads: int = 1):
        if workers < 1:
            raise ValueError("workers: at least 1")
        self._workers = workers
        self._threads = numba_threads
        self._lock = threading.Lock()
        self._warmer = BackgroundWarmer()
        self._pool = self._new_pool()

    def warm(self) -> None:
        """Start every process now rather than on the first jobs, and the background warmer."""
        with self._lock:
            for _ in range(self._workers):
                self._pool.submit(_ready)
        self._warmer.start()

    def _new_pool(self) -> ProcessPoolExecutor:
        context = pool_context(["wmrlab.jobs.pool_process", "wmrlab.jobs.execution", "wmrlab.jobs.tasks"])
        self._running = RunningJobs(context, self._workers)
        return ProcessPoolExecutor(self._workers, mp_context=context, initializer=_prepare,
                                   initargs=(self._threads, self._running))

    @property
    def slots(self) -> int:
        return self._workers

    def submit(self, invocation: Invocation) -> Future:
        with self._lock:
            try:
                future = self._pool.submit(_execute_marked, invocation)
            except BrokenProcessPool:
                self._replace()
                future = self._pool.submit(_execute_marked, invocation)
            # the pool it ran in, for lost_by_itself (the pool may have been replaced by then)
            future.wmrlab_pool = (self._running, self._pool._processes)
            return future

    def is_lost(self, exc: BaseException) -> bool:
        return isinstance(exc, BrokenProcessPool)

    def lost_by_itself(self, job_id: int, future: Future) -> bool:
        """A broken pool fails its jobs before it stops its live processes: the job whose process is dead
        already is the one that was lost by itself."""
        running, processes = getattr(future, "wmrlab_pool", (None, {}))
        pid = running.process_of(job_id) if running is not None else None
        if pid is None:
            return False  # it never started: waiting in the broken pool
        process = processes.get(pid)
        return process is None or process.exitcode is not None

    def abort(self, job_id: int, future: Future) -> bool:
        """Kill the process running `job_id`: the pool breaks, its neighbours are handed back to the queue
        without an attempt charged (`lost_by_itself`), and the pool is rebuilt (`recover`)."""
        running, _ = getattr(future, "wmrlab_pool", (None, {}))
        if running is None or future.done():
            return False
        return running.kill(job_id)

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
        return [p.pid for p in list((getattr(self._pool, "_processes", None) or {}).values())]

    def shutdown(self, wait: bool = True) -> None:
        """Stop at once: the background warmer and every pool process are killed, whatever they compile or
        run (the dispatcher has handed its running jobs back to the queue first); with `wait`, until they
        have exited (a few seconds at most)."""
        with self._lock:
            self._warmer.stop()
            processes = list((getattr(self._pool, "_processes", None) or {}).values())
            self._pool.shutdown(wait=False, cancel_futures=True)
            for process in processes:
                try:
                    process.kill()
                except (OSError, ValueError):  # gone already, or closed
                    pass
            if wait:
                for process in processes:
                    process.join(timeout=3)

    def describe(self) -> str:
        return f"local process pool of {self._workers} ({self._threads} numba thread(s) each)"


def _ready() -> None:
    """A no-op: submitting it makes the pool start a process."""


def _prepare(numba_threads: int, running: RunningJobs) -> None:
    """A new pool process: it dies with its parent (the forkserver), remembers the shared table, warms up."""
    global _running_here
    die_with_parent()
    # Ctrl-C reaches the terminal's whole process group: the server stops this process, and a job it runs is
    # handed back to the queue, rather than failed by a KeyboardInterrupt here
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    _running_here = running
    prepare_process(numba_threads)


_running_here: RunningJobs | None = None


def _execute_marked(invocation: Invocation) -> str:
    """`execute`, with this process marked as running the job meanwhile."""
    _running_here.mark(invocation.lease.job_id)
    try:
        return execute(invocation)
    finally:
        _running_here.mark(0)
