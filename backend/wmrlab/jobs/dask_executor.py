"""The cluster executor: claimed jobs run on the workers of a Dask distributed scheduler.

The database stays the record of jobs and leases. Dask's scheduler keeps nothing across a restart and its
cancel cannot stop a running task, so the dispatcher keeps renewing the lease of each job it sent, and
cancellation is cooperative (the task polls the database); a cancelled simulation's future is cancelled on
the cluster, which frees the dispatcher's slot at once. A worker lost mid-task makes the scheduler run
the task again elsewhere under the same lease; a task the cluster gives up on (KilledWorker) or drops
(scheduler restart, lost connection) is requeued in the database like a broken pool process. Every result is
written in one fenced transaction, so however often a task runs, its job is stored once.

Inside a job, a tuning's population batches of at least `batch_rows` gain sets are split into chunks that run
as tasks of their own on the cluster (`wmrlab.tuning.evaluation`); the job's own task secedes from its
worker's thread pool while it waits, so the chunks can use that thread too.
"""

from __future__ import annotations

import asyncio
import logging
import threading
import time
import uuid
from concurrent.futures import CancelledError, Future

from distributed import Client, KilledWorker, worker_client
from distributed.diagnostics.plugin import WorkerPlugin

from wmrlab.errors import WmrlabError
from wmrlab.jobs.execution import Invocation, execute, prepare_process
from wmrlab.jobs.executor import Executor
from wmrlab.settings.cluster_address import ClusterAddress

log = logging.getLogger("wmrlab.jobs")

CHUNK_PRIORITY = 10  # a running tuning's chunks go before jobs waiting on the cluster
_SLOTS_REFRESH_SECONDS = 1.0


class ExecutionLost(Exception):
    """The cluster dropped the task (cancelled by the scheduler, a lost connection): requeue the job."""


class DaskExecutor(Executor):
    def __init__(self, address: ClusterAddress, connect_timeout: float = 10.0):
        self.address = address
        self._connect_timeout = connect_timeout
        self._client = None
        self._lock = threading.Lock()
        self._remote: dict[str, object] = {}  # key -> distributed.Future, kept until it settles
        self._threads = 0
        self._threads_at = 0.0

    # -- connection ---------------------------------------------------------------------------------------
    def warm(self) -> None:
        """Connect, and have every worker (and every worker that joins later) load the compiled kernels."""
        self._connected()

    def _connected(self):
        with self._lock:
            if self._client is None:
                try:
                    client = Client(self.address.scheduler, timeout=self._connect_timeout, set_as_default=False)
                except (OSError, TimeoutError) as exc:
                    raise WmrlabError(f"executor: no Dask scheduler answers at {self.address.scheduler} "
                                      f"({exc})") from None
                client.register_plugin(KernelsLoaded())
                self._client = client
            return self._client

    @property
    def slots(self) -> int:
        if self.address.slots is not None:
            return self.address.slots
        now = time.monotonic()
        if now - self._threads_at > _SLOTS_REFRESH_SECONDS:
            try:
                self._threads = sum(self._connected().nthreads().values())
            except (OSError, TimeoutError, WmrlabError):
                log.warning("the Dask scheduler at %s does not answer", self.address.scheduler)
                self._threads = 0
            self._threads_at = now
        return self._threads

    # -- running ------------------------------------------------------------------------------------------
    def submit(self, invocation: Invocation) -> Future:
        client = self._connected()
        lease = invocation.lease
        key = f"wmrlab-job-{lease.job_id}-{lease.attempt}-{uuid.uuid4().hex[:8]}"
        local: Future = Future()
        local.set_running_or_notify_cancel()
        remote = client.submit(run_on_cluster, invocation, self.address, key=key, pure=False)
        with self._lock:
            self._remote[key] = remote
        remote.add_done_callback(lambda settled: self._settle(key, settled, local))
        return local

    def _settle(self, key: str, remote, local: Future) -> None:
        with self._lock:
            self._remote.pop(key, None)
        try:
            if remote.status == "finished":
                local.set_result(remote.result())
            elif remote.status == "error":
                local.set_exception(remote.exception())
            else:
                local.set_exception(ExecutionLost(f"task {key} is {remote.status} on the cluster"))
        except Exception as exc:  # the result could not be fetched (connection lost)
            if not local.done():
                local.set_exception(ExecutionLost(f"task {key}: {type(exc).__name__}: {exc}"))

    def is_lost(self, exc: BaseException) -> bool:
        return isinstance(exc, (ExecutionLost, KilledWorker, CancelledError, asyncio.CancelledError))

    def abort(self, job_id: int, future: Future) -> bool:
        """Cancel the job's future on the cluster: the scheduler releases the task (a worker thread already
        running it finishes it, its writes fenced out) and the dispatcher's slot takes the next job."""
        prefix = f"wmrlab-job-{job_id}-"
        with self._lock:
            client = self._client
            remote = [f for key, f in self._remote.items() if key.startswith(prefix)]
        if client is None or not remote or future.done():
            return False
        client.cancel(remote)
        return True

    def running_keys(self) -> list[str]:
        with self._lock:
            return list(self._remote)

    def shutdown(self, wait: bool = True) -> None:
        """Disconnect; tasks still on the cluster finish there but their writes are fenced out."""
        with self._lock:
            client, self._client = self._client, None
            remote = list(self._remote.values())
            self._remote.clear()
        if client is None:
            return
        try:
            if remote:
                client.cancel(remote)
        finally:
            client.close(timeout=10)

    def describe(self) -> str:
        fan_out = (f"tuning batches of >= {self.address.batch_rows} in chunks of {self.address.chunk_rows}"
                   if self.address.batch_rows else "no tuning fan-out")
        slots = (f"{self.address.slots} jobs at once" if self.address.slots is not None
                 else "a job per worker thread")
        return f"Dask cluster at {self.address.scheduler} ({slots}, {fan_out})"


# -- on the workers ---------------------------------------------------------------------------------------
class KernelsLoaded(WorkerPlugin):
    """Loads the compiled kernels on each worker when it starts, off its event loop."""

    name = "wmrlab-kernels"
    idempotent = True

    async def setup(self, worker) -> None:
        await asyncio.get_running_loop().run_in_executor(None, prepare_process, 1)


def run_on_cluster(invocation: Invocation, address: ClusterAddress) -> str:
    """The task of one job attempt on a worker: `execute` with the tuning fan-out of the cluster."""
    from wmrlab.tuning.evaluation import BatchFanOut

    _bound_numba(address.numba_threads)
    fan_out = None
    if address.batch_rows:
        fan_out = BatchFanOut(_ClusterChunks(address.numba_threads), address.batch_rows, address.chunk_rows)
    return execute(invocation, fan_out=fan_out)


class _ClusterChunks:
    """A ChunkMap: each chunk a task on the cluster, gathered while this task is seceded from its thread."""

    def __init__(self, numba_threads: int):
        self.numba_threads = numba_threads

    def __call__(self, objective, chunks):
        batch = uuid.uuid4().hex[:12]
        keys = [f"wmrlab-population-chunk-{batch}-{i}" for i in range(len(chunks))]
        with worker_client() as client:
            futures = client.map(evaluate_chunk, [objective] * len(chunks), chunks,
                                 [self.numba_threads] * len(chunks), key=keys, pure=False, priority=CHUNK_PRIORITY)
            return client.gather(futures)


def evaluate_chunk(objective, genes, numba_threads: int = 1):
    _bound_numba(numba_threads)
    return objective(genes)


def _bound_numba(threads: int) -> None:
    """numba's thread count is per calling thread: set it in the thread that runs the task."""
    import numba

    numba.set_num_threads(max(1, min(threads, numba.config.NUMBA_NUM_THREADS)))
