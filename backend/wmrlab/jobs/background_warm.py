"""Every registered controller's loops compiled into the on-disk cache behind the jobs, never ahead of them.

A job compiles only the loops it runs (`wmrlab.jobs.compile_watch` says so on the job); the rest are compiled
here, in a process of its own at the scheduler's idle class (SCHED_IDLE, else nice 19): it gets the cores only
while no job wants them, so a job ready to run never waits for it, and later first jobs find their loops cached.
It holds no job and writes only numba's cache, whose files are replaced atomically: it is killed when the
service or worker stops, whatever it is doing.
"""

from __future__ import annotations

import logging
import multiprocessing
import os
import signal

log = logging.getLogger("wmrlab.jobs")


class BackgroundWarmer:
    """One warming process per executor, started by `start` and killed by `stop`."""

    def __init__(self) -> None:
        self._process: multiprocessing.process.BaseProcess | None = None

    def start(self) -> None:
        if self._process is not None:
            return
        # spawned: a fresh interpreter, sharing neither the server's threads nor the job pool's forkserver
        context = multiprocessing.get_context("spawn")
        self._process = context.Process(target=warm_at_idle_priority, args=(os.getpid(),),
                                        name="wmrlab-background-warm", daemon=True)
        self._process.start()

    @property
    def pid(self) -> int | None:
        return self._process.pid if self._process is not None else None

    def stop(self, timeout: float = 2.0) -> None:
        process, self._process = self._process, None
        if process is None:
            return
        if process.is_alive():
            process.kill()
        process.join(timeout)


def lower_priority() -> None:
    """This process to the idle scheduling class, or to the lowest nice value where that is not available."""
    try:
        os.sched_setscheduler(0, os.SCHED_IDLE, os.sched_param(0))
    except (AttributeError, OSError):
        try:
            os.nice(19)
        except OSError:
            pass


def warm_at_idle_priority(parent: int) -> None:
    """The warming process: idle priority, one numba thread, gone with its parent, then `warm_kernels`."""
    from wmrlab.parent_death import exit_when_orphaned

    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C reaches the whole group: the parent stops this one
    exit_when_orphaned(parent)
    lower_priority()
    import numba

    from wmrlab.core.specialise import warm_kernels

    numba.set_num_threads(1)
    try:
        warm_kernels()
    except Exception:  # a broken plug-in fails its own jobs, with their error; nothing to add here
        log.debug("background warm-up stopped", exc_info=True)
