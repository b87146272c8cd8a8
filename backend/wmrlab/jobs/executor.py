"""The executor behind the dispatcher: where claimed jobs run — a local process pool, or a Dask cluster.

An executor only runs `execute(invocation)` somewhere and reports through a future; the database stays the
record of jobs and leases, so an executor need not be durable.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from concurrent.futures import Future

from wmrlab.errors import WmrlabError
from wmrlab.jobs.execution import Invocation


class Executor(ABC):
    @property
    @abstractmethod
    def slots(self) -> int:
        """How many jobs it runs at once (the dispatcher claims no more than that)."""

    @abstractmethod
    def submit(self, invocation: Invocation) -> Future:
        """Start `execute(invocation)`; the future's result is its return value."""

    @abstractmethod
    def is_lost(self, exc: BaseException) -> bool:
        """Whether a future's exception means the execution was lost (requeue) rather than the task failing."""

    def lost_by_itself(self, job_id: int, future: Future) -> bool:
        """After a lost execution: whether it was lost by itself (its own process or worker died: an attempt
        is charged) rather than along with another job's (requeued without charging one)."""
        return True

    def abort(self, job_id: int, future: Future) -> bool:
        """Stop the execution of `job_id` now (a cancelled or overdue job whose end is recorded already), so
        that its slot takes the next job; False when this executor cannot. Its late writes are fenced out
        either way."""
        return False

    def warm(self) -> None:
        """Get ready for the first job (start processes, connect to a cluster)."""

    def recover(self) -> None:
        """Called after a lost execution (rebuild a broken pool)."""

    @abstractmethod
    def shutdown(self, wait: bool = True) -> None:
        ...

    def describe(self) -> str:
        return type(self).__name__


def make_executor(name: str, workers: int, numba_threads: int) -> Executor:
    """The executor named by the `executor` setting: `local`, or `dask://HOST:PORT` (see cluster_address)."""
    from wmrlab.settings.cluster_address import parse_executor

    address = parse_executor(name)
    if address is None:
        from wmrlab.jobs.local_pool import LocalPoolExecutor

        return LocalPoolExecutor(workers, numba_threads)
    try:
        from wmrlab.jobs.dask_executor import DaskExecutor
    except ImportError as exc:
        raise WmrlabError(f"executor: {name!r} needs Dask distributed ({exc}); install wmrlab[dask]") from None
    return DaskExecutor(address)
