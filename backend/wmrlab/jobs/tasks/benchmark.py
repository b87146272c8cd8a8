"""The `benchmark` task: every cell's tuning, each stored under the lease as it completes, the report at the end.

A new attempt (a restarted server, a lost worker) reads the cells stored by earlier attempts and tunes only
the others. On a Dask cluster (`ctx.fan_out`) the cells go out in waves, each cell a task of its own, through
the executor's chunk map; in a local pool they run here one by one. Cancellation is polled between cells (or
waves) and, here, between chunks of each cell's batches; a cancelled benchmark keeps its finished cells and a
report of them. A benchmark whose client holds more than its share of the workers yields between cells or
inside one (`Turns`): it is queued again and its next attempt tunes the cells not stored yet.
"""

from __future__ import annotations

import time
from typing import Any

from wmrlab.db.repositories.benchmarks import BenchmarkStore
from wmrlab.db.job_states import JobStatus
from wmrlab.jobs.context import TaskContext
from wmrlab.jobs.tasks.turns import Turns

CLUSTER_WAVE = 16  # cells handed to the cluster at once (and stored together)


class CellsOf:
    """A picklable chunk runner for the cluster: the CellResults (as dicts) of a list of cells."""

    def __init__(self, spec: dict[str, Any]):
        self.spec = spec

    def __call__(self, cells) -> list[dict[str, Any]]:
        from wmrlab.benchmark import BenchmarkSpec
        from wmrlab.benchmark.runner import run_chunk

        return [r.as_dict() for r in run_chunk(BenchmarkSpec.parse(self.spec), [tuple(c) for c in cells])]


def benchmark_task(payload: dict[str, Any], ctx: TaskContext) -> str:
    from wmrlab.benchmark import BenchmarkSpec, CellResult, benchmark_report, run_benchmark

    spec = BenchmarkSpec.parse(payload["spec"])
    store = BenchmarkStore(ctx.db)
    benchmark_id = ctx.write(lambda s: store.create(s, job_id=ctx.job_id, name=payload.get("name") or spec.name,
                                                    spec=spec.normalised(), total=spec.cell_count))
    ctx.write(lambda s: store.start(s, benchmark_id))
    done = [CellResult.from_dict(c) for c in store.cells(benchmark_id)]
    start = time.monotonic()

    def on_cell(result, finished: int, total: int) -> None:
        def write(session) -> None:
            store.add_cells(session, benchmark_id, [result.as_dict()])
            job = ctx.jobs.fenced(session, ctx.lease)
            job.progress = finished / total
            ctx.jobs.add_event(session, job, "progress", {
                "benchmark_id": benchmark_id, "done": finished, "total": total, "cell": result.key,
                "best_objective": result.best_objective, "elapsed": time.monotonic() - start})

        ctx.write(write)

    options: dict[str, Any] = {}
    if ctx.fan_out is not None:
        runner = CellsOf(spec.normalised())

        def on_cluster(spec_, cells):
            chunks = ctx.fan_out.map_chunks(runner, [[list(c)] for c in cells])
            return [CellResult.from_dict(d) for chunk in chunks for d in chunk]

        options = {"chunk_size": CLUSTER_WAVE, "map_chunk": on_cluster}
    turns = Turns(ctx)  # a yielded benchmark keeps its stored cells; the next attempt tunes the others
    results, cancelled = run_benchmark(spec, on_cell=on_cell, should_stop=turns, done=done,
                                       stop_inside=turns, **options)
    if cancelled and turns.yielded:
        return turns.hand_back({"cells": len(results)})
    elapsed = time.monotonic() - start
    report = benchmark_report(spec, results, cancelled, elapsed=elapsed)
    report.pop("cells")  # stored one row each
    extra = {"benchmark_id": benchmark_id}
    if cancelled:
        ctx.complete([], {}, extra=extra, status=JobStatus.CANCELLED, before=lambda s: store.finish(
            s, benchmark_id, status="cancelled", report=report, elapsed=elapsed))
        return "cancelled"
    ctx.complete([], {}, extra=extra, before=lambda s: store.finish(s, benchmark_id, status="succeeded",
                                                                      report=report, elapsed=elapsed))
    return "succeeded"
