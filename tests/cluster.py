"""A Dask LocalCluster with real worker processes for the tests, and what the tests do with it."""

from __future__ import annotations

import logging
import os
import signal
import time

WORKERS = 2


def start_cluster():
    """Two worker processes of one thread each (as `dask worker --nworkers 2 --nthreads 1`), under nannies
    that restart a worker that dies."""
    from distributed import LocalCluster

    return LocalCluster(n_workers=WORKERS, threads_per_worker=1, processes=True, dashboard_address=None,
                        silence_logs=logging.ERROR)


def executor_url(cluster, **options) -> str:
    """The `executor` setting that names `cluster` (`dask://HOST:PORT?…`)."""
    query = "&".join(f"{k}={v}" for k, v in options.items())
    return cluster.scheduler_address.replace("tcp://", "dask://", 1) + (f"?{query}" if query else "")


def wait_for_workers(cluster, count: int = WORKERS, timeout: float = 60.0) -> None:
    """Until `count` workers are connected to the scheduler (after one was killed and restarted)."""
    deadline = time.monotonic() + timeout
    while len(cluster.scheduler.workers) < count:
        assert time.monotonic() < deadline, f"{len(cluster.scheduler.workers)} of {count} Dask workers"
        time.sleep(0.1)


def processing(cluster) -> dict[str, list[str]]:
    """Worker address -> the keys of the tasks it is running or has queued."""
    workers = list(cluster.scheduler.workers.items())  # the scheduler runs in the cluster's own thread
    return {address: [ts.key for ts in list(ws.processing)] for address, ws in workers}


def kill_worker_running(cluster, key_prefix: str) -> int:
    """SIGKILL the worker process that runs a task whose key starts with `key_prefix`; returns its pid."""
    for address, keys in processing(cluster).items():
        if any(str(k).startswith(key_prefix) for k in keys):
            for nanny in list(cluster.workers.values()):
                if nanny.worker_address == address and nanny.pid:
                    os.kill(nanny.pid, signal.SIGKILL)
                    return nanny.pid
    raise AssertionError(f"no worker runs a task {key_prefix}…: {processing(cluster)}")
