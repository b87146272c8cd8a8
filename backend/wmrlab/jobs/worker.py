"""`wmrlab worker`: the dispatcher loop as a process of its own, against the same database as the server."""

from __future__ import annotations

import logging
import signal
import threading

from wmrlab.db.engine import connect
from wmrlab.db.migrate import check_schema
from wmrlab.db.schema_objects import require_migrations_schema
from wmrlab.jobs.dispatcher import Dispatcher
from wmrlab.jobs.executor import make_executor
from wmrlab.settings import Settings

log = logging.getLogger("wmrlab.jobs")


def run_worker(settings: Settings, *, burst: bool = False, stop: threading.Event | None = None) -> int:
    """Execute jobs until stopped (SIGINT/SIGTERM, or `stop`); with `burst`, until the queue is empty.
    Returns the number of executions."""
    db = connect(settings.database_url, settings.sqlite_busy_timeout)
    require_migrations_schema(db, check_schema(db), "running its jobs")
    stop = stop or threading.Event()
    if threading.current_thread() is threading.main_thread():
        for sig in (signal.SIGINT, signal.SIGTERM):
            signal.signal(sig, lambda *_: stop.set())
    executor = make_executor(settings.executor, max(1, settings.workers), settings.numba_threads())
    dispatcher = Dispatcher(db, executor, settings).start()
    log.info("worker %s: %s on %s", dispatcher.owner, executor.describe(), db.describe())
    try:
        while not stop.wait(0.2):
            if burst and dispatcher.idle():
                break
    finally:
        dispatcher.stop(grace=1.0)  # the jobs still running go back to the queue; their processes are killed
    return dispatcher.executed
