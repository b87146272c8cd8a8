"""Cells tuned side by side: a pool of processes, each simulating on one numba thread.

Cells are independent tunings, so on W cores W processes of one thread keep every core busy: while one
process runs an optimizer's own Python (TPE's model, CMA-ES's update, pygad's generation), the others
simulate, where one process of W numba threads would leave W − 1 cores idle meanwhile.

    results, cancelled = run_on_workers(spec, workers=2, on_cell=print)

`CellPool(workers)(spec, cells)` yields each cell's CellResult as it finishes (in any order);
`run_benchmark` puts them back in the spec's order.
"""

from __future__ import annotations

import os
import time
from collections.abc import Iterator
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait

from wmrlab.benchmark.result import CellResult
from wmrlab.benchmark.runner import Cell, run_benchmark, run_cell
from wmrlab.benchmark.spec import BenchmarkSpec
from wmrlab.parent_death import die_with_parent, pool_context

WAVE_PER_WORKER = 64  # cells handed out between two polls of should_stop, per process


def default_workers() -> int:
    """The cores this process may use."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not on Linux
        return max(1, os.cpu_count() or 1)


class CellPool:
    """`cpu_seconds`: the CPU time its processes spent tuning the cells yielded so far."""

    def __init__(self, workers: int | None = None):
        self.workers = default_workers() if workers is None else workers
        if self.workers < 1:
            raise ValueError(f"workers: got {self.workers}; at least 1")
        context = pool_context(["wmrlab.benchmark.pool"])
        self._executor = ProcessPoolExecutor(self.workers, mp_context=context, initializer=prepare_process)
        self.cpu_seconds = 0.0

    def warm(self) -> None:
        """Start every process now (each loads the compiled loops) rather than with the first cells."""
        wait([self._executor.submit(os.getpid) for _ in range(self.workers)])

    @property
    def wave(self) -> int:
        return WAVE_PER_WORKER * self.workers

    def __call__(self, spec: BenchmarkSpec, cells: list[Cell]) -> Iterator[CellResult]:
        pending = {self._executor.submit(_tune, spec, cell) for cell in cells}
        try:
            while pending:
                finished, pending = wait(pending, return_when=FIRST_COMPLETED)
                for future in finished:
                    result, cpu = future.result()
                    self.cpu_seconds += cpu
                    yield CellResult.from_dict(result)
        finally:
            for future in pending:
                future.cancel()

    def close(self) -> None:
        self._executor.shutdown(wait=True, cancel_futures=True)

    def __enter__(self) -> CellPool:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def run_on_workers(spec: BenchmarkSpec, workers: int | None = None,
                   **options) -> tuple[list[CellResult], bool]:
    """`run_benchmark` on a CellPool of `workers` processes (default: one per core, at most one per cell);
    with one, in this process."""
    workers = min(default_workers() if workers is None else workers, spec.cell_count)
    if workers == 1:
        return run_benchmark(spec, **options)
    with CellPool(workers) as pool:
        return run_benchmark(spec, map_chunk=pool, chunk_size=pool.wave, **options)


def prepare_process(numba_threads: int = 1) -> None:
    """A process that tunes cells: it dies with its parent, runs `numba_threads` in this thread, and has every
    controller's compiled loops and every optimizer's library loaded before its first cell."""
    import importlib

    import numba

    from wmrlab.core.specialise import warm_kernels

    die_with_parent()
    numba.set_num_threads(numba_threads)
    warm_kernels()
    for module in ("ga", "de", "cmaes", "tpe", "random_search"):
        importlib.import_module(f"wmrlab.tuning.optimizers.{module}")


def _tune(spec: BenchmarkSpec, cell: Cell) -> tuple[dict, float]:
    """The cell's result and the CPU seconds this process spent on it (its only work meanwhile)."""
    start = time.process_time()
    result = run_cell(spec, cell).as_dict()
    return result, time.process_time() - start
