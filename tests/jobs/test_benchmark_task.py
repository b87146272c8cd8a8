"""The benchmark task on a real process pool and on the Dask cluster (the job's task tuning the cells, or handing
them to the workers as tasks of their own): stored cells against the benchmark run directly, a progress event
per cell, resumption that keeps the cells an earlier attempt stored, cancellation."""

from __future__ import annotations

import pytest

from tests.jobs.helpers import wait_for
from wmrlab.db.repositories.benchmarks import BenchmarkStore
from wmrlab.benchmark import BenchmarkSpec, CellResult, run_benchmark
from wmrlab.benchmark.runner import run_cell
from wmrlab.jobs.benchmark_submission import benchmark_payload, benchmark_spec, submit_benchmark
from wmrlab.jobs.dispatcher import Dispatcher
from wmrlab.jobs.submission import Labels
from wmrlab.scenario import SpecValidationError

BENCHMARK = {"controllers": ["bsc"], "scenarios": ["linear-origin", "circle"], "optimizers": ["de", "random"],
             "budget": 20, "population": 10, "seeds": 2}


@pytest.fixture(params=["local", pytest.param("dask", marks=pytest.mark.dask),
                        pytest.param("dask-cells", marks=pytest.mark.dask)])
def executor(request):
    """A local pool of one process; the Dask cluster running each job as one task; the cluster with the
    benchmark's cells fanned out to its workers (`batch_rows` set), CLUSTER_WAVE at a time."""
    from wmrlab.jobs.executor import make_executor

    name = "local"
    if request.param != "local":
        from tests.cluster import executor_url

        options = {"batch_rows": 10, "chunk_rows": 5} if request.param == "dask-cells" else {}
        name = executor_url(request.getfixturevalue("cluster"), **options)
    executor = make_executor(name, workers=1, numba_threads=1)
    yield executor
    executor.shutdown()


@pytest.fixture
def dispatcher(stores, settings, executor):
    d = Dispatcher(stores.db, executor, settings).start()
    yield d
    d.stop(grace=0)


def _submit(stores, data: dict, **labels):
    spec = benchmark_spec(data, max_work=1e12)
    job, benchmark_id, _ = submit_benchmark(stores.jobs, stores.runs, BenchmarkStore(stores.db), spec,
                                            benchmark_payload(spec, Labels(**labels)), max_attempts=3)
    return spec, job, benchmark_id


def _without_time(cells):
    return [{**c, "elapsed": 0} for c in cells]


def test_a_benchmark_stores_what_running_it_directly_computes(stores, dispatcher):
    spec, job, benchmark_id = _submit(stores, BENCHMARK, name="mine")
    assert BenchmarkStore(stores.db).get(benchmark_id).status == "queued"
    done = wait_for(stores, job.id, timeout=120)
    assert done.status == "succeeded", done.error
    assert done.result["benchmark_id"] == benchmark_id
    store = BenchmarkStore(stores.db)
    record = store.get(benchmark_id)
    assert (record.status, record.done, record.total, record.name) == ("succeeded", 8, 8, "mine")
    direct, _ = run_benchmark(BenchmarkSpec.parse(BENCHMARK))
    stored = sorted(store.cells(benchmark_id), key=lambda c: (c["scenario"], c["optimizer"], c["seed"]))
    expected = sorted((r.as_dict() for r in direct), key=lambda c: (c["scenario"], c["optimizer"], c["seed"]))
    assert _without_time(stored) == _without_time(expected)
    assert record.report["complete"] and record.report["simulations"] == 160
    progress = [e.data for e in stores.jobs.events_after(job.id) if e.event == "progress"]
    assert [p["done"] for p in progress] == list(range(1, 9)) and progress[-1]["total"] == 8


def test_a_new_attempt_keeps_the_cells_stored_and_tunes_only_the_others(stores, settings, executor):
    spec, job, benchmark_id = _submit(stores, BENCHMARK)
    store = BenchmarkStore(stores.db)
    earlier = [run_cell(spec, cell) for cell in spec.cells()[:3]]
    marked = [{**r.as_dict(), "elapsed": 1234.5} for r in earlier]  # as an attempt that was killed left them
    with stores.db.write() as session:
        store.add_cells(session, benchmark_id, marked)
    d = Dispatcher(stores.db, executor, settings).start()
    try:
        done = wait_for(stores, job.id, timeout=120)
    finally:
        d.stop(grace=0)
    assert done.status == "succeeded", done.error
    cells = store.cells(benchmark_id)
    assert len(cells) == 8 and sum(c["elapsed"] == 1234.5 for c in cells) == 3
    tuned = [e.data["cell"] for e in stores.jobs.events_after(job.id) if e.event == "progress"]
    assert len(tuned) == 5 and not set(tuned) & {r.key for r in earlier}


def test_a_killed_pool_process_resumes_the_benchmark_without_tuning_a_cell_twice(stores, settings):
    import os
    import signal

    from wmrlab.jobs.local_pool import LocalPoolExecutor

    spec, job, benchmark_id = _submit(stores, {**BENCHMARK, "budget": 60, "seeds": 4})
    executor = LocalPoolExecutor(1, 1)
    d = Dispatcher(stores.db, executor, settings).start()
    try:
        wait_for(stores, job.id, timeout=120, until=lambda j: BenchmarkStore(stores.db).get(benchmark_id).done >= 2)
        (pid,) = executor.pids()
        os.kill(pid, signal.SIGKILL)
        done = wait_for(stores, job.id, timeout=240)
    finally:
        d.stop(grace=0)
    assert done.status == "succeeded" and done.attempts == 2, done.error
    tuned = [e.data["cell"] for e in stores.jobs.events_after(job.id, limit=1000) if e.event == "progress"]
    assert len(tuned) == len(set(tuned)) == spec.cell_count  # each cell tuned by one attempt only
    record = BenchmarkStore(stores.db).get(benchmark_id)
    assert record.done == spec.cell_count and record.report["complete"]


def test_cancel_stops_between_cells_and_keeps_the_finished_ones(stores, dispatcher):
    spec, job, benchmark_id = _submit(stores, {**BENCHMARK, "budget": 200, "seeds": 20})
    wait_for(stores, job.id, timeout=120, until=lambda j: j.progress > 0)
    stores.jobs.request_cancel(job.id)
    done = wait_for(stores, job.id, timeout=120)
    assert done.status == "cancelled"
    record = BenchmarkStore(stores.db).get(benchmark_id)
    assert record.status == "cancelled" and 0 < record.done < 80
    assert record.report["cells_done"] == record.done and not record.report["complete"]
    tuned = [e.data["cell"] for e in stores.jobs.events_after(job.id, limit=1000) if e.event == "progress"]
    stored = [CellResult.from_dict(c).key for c in BenchmarkStore(stores.db).cells(benchmark_id)]
    assert sorted(tuned) == sorted(stored)  # every finished cell stored and reported, none twice


@pytest.mark.dask
@pytest.mark.parametrize("options", [{}, {"batch_rows": 10, "chunk_rows": 5}], ids=["job-task", "cells"])
def test_a_killed_dask_worker_resumes_the_benchmark_without_storing_a_cell_twice(stores, settings, cluster,
                                                                                 options):
    from tests.cluster import executor_url, kill_worker_running, wait_for_workers
    from wmrlab.jobs.executor import make_executor

    spec, job, benchmark_id = _submit(stores, {**BENCHMARK, "budget": 60, "seeds": 8})
    executor = make_executor(executor_url(cluster, **options), workers=1, numba_threads=1)
    d = Dispatcher(stores.db, executor, settings).start()
    try:
        wait_for(stores, job.id, timeout=120,
                 until=lambda j: BenchmarkStore(stores.db).get(benchmark_id).done >= 2)
        kill_worker_running(cluster, f"wmrlab-job-{job.id}-")
        done = wait_for(stores, job.id, timeout=240)
    finally:
        d.stop(grace=0)
        executor.shutdown()
    assert done.status == "succeeded", done.error
    tuned = [e.data["cell"] for e in stores.jobs.events_after(job.id, limit=1000) if e.event == "progress"]
    assert len(tuned) == len(set(tuned)) == spec.cell_count  # each cell stored and reported once
    record = BenchmarkStore(stores.db).get(benchmark_id)
    assert record.done == spec.cell_count and record.report["complete"]
    wait_for_workers(cluster)


def test_a_bad_spec_is_refused_with_its_field():
    with pytest.raises(SpecValidationError) as exc:
        benchmark_spec({"optimizers": ["pso"]}, max_work=1e12)
    assert exc.value.errors[0]["field"] == "spec.optimizers.0"
    with pytest.raises(SpecValidationError) as exc:
        benchmark_spec(BENCHMARK, max_work=1000)
    assert exc.value.errors[0]["field"] == "spec.scenarios.0"
