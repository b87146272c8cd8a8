"""The local pool's processes: they die with the server that started them, and say which job each one runs.

A server killed with SIGKILL runs no shutdown code, so its pool must end by itself: `wmrlab.parent_death`
kills the forkserver when the server goes and every pool process when the forkserver goes.

When one pool process dies, Python's pool breaks and fails every job it holds; `RunningJobs` tells the job
whose own process died (charged an attempt) from its neighbours (requeued free), and kills the process of a
job that was cancelled while it ran (the computation cannot be interrupted otherwise).
"""

from __future__ import annotations

import os
import signal


class RunningJobs:
    """(process id, job id) pairs in shared memory, one per pool process; job id 0 while a process is idle."""

    def __init__(self, context, processes: int):
        self._table = context.Array("q", 2 * processes)

    def mark(self, job_id: int) -> None:
        """In a pool process: it now runs `job_id` (0: nothing)."""
        pid, table = os.getpid(), self._table
        with table.get_lock():
            slots = range(0, len(table), 2)
            mine = next((i for i in slots if table[i] == pid), None)
            if mine is None:
                mine = next(i for i in slots if table[i] == 0)
                table[mine] = pid
            table[mine + 1] = job_id

    def kill(self, job_id: int) -> bool:
        """In the server: SIGKILL the process running `job_id`, if one still is. Under the table's lock, so the
        process cannot have moved on to another job meanwhile (it marks the end of each job under that lock)."""
        table = self._table
        with table.get_lock():
            pid = next((table[i] for i in range(0, len(table), 2) if table[i + 1] == job_id), None)
            if pid is None:
                return False
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                return False
            return True

    def process_of(self, job_id: int) -> int | None:
        """In the server: the process running `job_id`, if one is."""
        table = self._table
        with table.get_lock():
            return next((table[i] for i in range(0, len(table), 2) if table[i + 1] == job_id), None)
