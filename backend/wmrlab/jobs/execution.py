"""What an executor runs for one claimed job, wherever it runs (a pool process, a cluster worker).

`execute` opens the database itself, runs the registered task under the job's lease and returns how it ended;
every result is written by the task, fenced by the lease, so the caller only has to know if it was lost.
"""

from __future__ import annotations

import logging
import traceback
from dataclasses import dataclass
from typing import Any

from wmrlab.db.engine import connect
from wmrlab.db.records import Lease

log = logging.getLogger("wmrlab.jobs")


@dataclass(frozen=True)
class Invocation:
    task: str
    lease: Lease
    payload: dict[str, Any]
    database_url: str
    busy_timeout: float = 60.0


def execute(invocation: Invocation, fan_out=None) -> str:
    """Run one attempt; returns "succeeded", "failed", "cancelled" or "fenced" (the lease was lost).
    `fan_out` (a `wmrlab.tuning.evaluation.BatchFanOut`) sends a tuning's large batches elsewhere."""
    from wmrlab.jobs.context import LeaseLost, TaskContext
    from wmrlab.jobs.tasks import TASKS

    from wmrlab.jobs.compile_watch import watching_compiles

    ctx = TaskContext(connect(invocation.database_url, invocation.busy_timeout), invocation.lease, fan_out)
    try:
        with watching_compiles(ctx.note):  # a first run on this machine compiles its loops: the job says so
            return TASKS[invocation.task].run(invocation.payload, ctx)
    except LeaseLost:
        return "fenced"
    except Exception as exc:  # the task's own failure: recorded on the job, not retried
        log.debug("job %s failed:\n%s", invocation.lease.job_id, traceback.format_exc())
        return "failed" if ctx.fail(f"{type(exc).__name__}: {exc}") else "fenced"


def prepare_process(numba_threads: int) -> None:
    """Initialise a worker process: bound numba's threads. Nothing is compiled beforehand: each job compiles
    (or loads from the shared on-disk cache) only the loops it runs, on their first call."""
    import numba

    numba.set_num_threads(max(1, min(numba_threads, numba.config.NUMBA_NUM_THREADS)))
