"""Figures of the fair benchmark (`wmrlab benchmark`): the default benchmark's wall time and simulations per
second beside a single thesis tuning's, and a slice of cells in one process, on a pool of processes and on
a Dask LocalCluster.

A slice of the default benchmark (experiments/benchmarks/default.toml) runs first as `wmrlab benchmark` runs
it (one process per core): every controller × optimizer on SLICE_SCENARIOS with one seed, the default's mix
of controllers and optimizers. Every suite scenario has the same horizon and step, so the default's CPU time
is the slice's times the ratio of their cells. `wmrlab bench --only benchmark` then runs the default whole
and prints its measured wall and CPU time beside that estimate; with `--quick` only the slice runs, and the
default's figure is the estimate, said so in its name.

Then the machine benchmark's figures (`machine_benchmark.py`). The machine's other load stretches every wall
time; the CPU seconds the tunings took are printed beside them (on W otherwise idle cores the wall time is
about CPU seconds / W).
"""

from __future__ import annotations

import os
import time

from wmrlab.benchmark import BenchmarkSpec
from wmrlab.benchmark.pool import CellPool, default_workers, prepare_process
from wmrlab.benchmark.runner import Cell, run_benchmark, run_cell
from wmrlab.paths import experiments_dir
from wmrlab.scenario import load_document
from wmrlab.tuning import TuningSpec, run_tuning

# one scenario of each kind, two of them disturbed
SLICE_SCENARIOS = ("linear-p2_1_90", "eight-p0_m3_120+disturbance", "circle", "varying-speed+disturbance")


def _timed_run(spec: BenchmarkSpec, workers: int, started: bool = False) -> tuple[float, float, int]:
    """(wall seconds, CPU seconds of the tunings, simulations) of the whole benchmark on `workers` processes:
    the pool's start included, as `wmrlab benchmark` runs it, unless `started`."""
    start = time.perf_counter()
    with CellPool(workers) as pool:
        if started:
            pool.warm()
            start = time.perf_counter()
        results, _ = run_benchmark(spec, map_chunk=pool, chunk_size=pool.wave)
    return time.perf_counter() - start, pool.cpu_seconds, sum(r.evaluations for r in results)


def _tune_on_worker(spec: BenchmarkSpec, cell: Cell) -> dict:
    """A Dask task: one cell on one numba thread (numba's thread count is per calling thread)."""
    import numba

    numba.set_num_threads(1)
    return run_cell(spec, cell).as_dict()


def _dask_run(spec: BenchmarkSpec, workers: int) -> tuple[float, int] | None:
    """(wall seconds, simulations) of the benchmark's cells as tasks on a LocalCluster of `workers`
    single-threaded worker processes (started and warmed before the clock starts); None without Dask."""
    try:
        from distributed import Client, LocalCluster
    except ImportError:
        return None
    import logging

    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None,
                      silence_logs=logging.ERROR) as cluster, Client(cluster) as client:
        client.run(prepare_process)
        start = time.perf_counter()
        futures = client.map(_tune_on_worker, [spec] * spec.cell_count, spec.cells(), pure=False)
        results = client.gather(futures)
        return time.perf_counter() - start, sum(r["evaluations"] for r in results)


def _figure(name: str, wall: float, cpu: float, simulations: int, note: str, **extra) -> dict:
    return {"name": name, "value": wall / 60, "unit": "min", **extra,
            "note": f"{simulations:,} simulations, {simulations / wall:,.0f} per second of wall time, "
                    f"{cpu:,.0f} CPU s of tuning ({simulations / cpu:,.0f} simulations per CPU second); "
                    f"{note}"}


def figures(quick: bool = False) -> list[dict]:
    path = experiments_dir() / "tuning" / "bsc_npid.toml"
    thesis = TuningSpec.parse(load_document(path), base_dir=path.parent)
    run_tuning(thesis.model_copy(update={"generations": 1}))  # loads the compiled kernels
    start = time.perf_counter()
    single = run_tuning(thesis)
    single_wall = time.perf_counter() - start
    single_rate = single.evaluations / single_wall
    workers = default_workers()

    default = BenchmarkSpec.parse(load_document(experiments_dir() / "benchmarks" / "default.toml"))
    sliced = default.model_copy(update={"scenarios": list(SLICE_SCENARIOS), "seeds": 1})
    load = os.getloadavg()[0]
    slice_wall, slice_cpu, slice_sims = _timed_run(sliced, workers)
    scale = default.cell_count / sliced.cell_count
    estimate_cpu = slice_cpu * scale
    shape = (f"{len(default.controllers)} controllers × {len(default.scenarios)} scenarios × "
             f"{len(default.optimizers)} optimizers × {default.seeds} seeds × {default.budget} simulations")
    out = [
        {"name": "benchmark: one thesis tuning (BSC+NPID, GA 30×30)", "value": single_wall, "unit": "s",
         "note": f"{single.evaluations} simulations of 5 s at dt 1 ms: {single_rate:,.0f} simulations/s"},
        _figure(f"benchmark: slice of {sliced.cell_count} tunings on {workers} processes", slice_wall,
                slice_cpu, slice_sims, f"every controller × optimizer on {', '.join(SLICE_SCENARIOS)}, seed "
                            f"{default.first_seed}; load average {load:.1f} on {workers} cores"),
        {"name": f"benchmark: default benchmark on {workers} idle cores (estimated from the slice)",
         "value": estimate_cpu / workers / 60, "unit": "min", "baseline": single_wall / 60,
         "ratio": estimate_cpu / workers / single_wall,
         "note": f"{shape} = {default.cell_count:,} tunings ({scale:g} × the slice): the slice's "
                 f"{slice_cpu:,.0f} CPU s × {scale:g} = {estimate_cpu:,.0f} CPU s over {workers} cores; "
                 "baseline: the single tuning"},
    ]
    if not quick:
        load = os.getloadavg()[0]
        wall, cpu, simulations = _timed_run(default, workers)
        out.append(_figure(f"benchmark: default benchmark on {workers} processes (measured)", wall, cpu,
                           simulations, f"{shape}; load average {load:.1f} at the start, "
                                        f"{os.getloadavg()[0]:.1f} at the end; the slice estimated "
                                        f"{estimate_cpu:,.0f} CPU s", baseline=single_wall / 60,
                           ratio=wall / single_wall))
        out.append({"name": "benchmark: simulations per second, default benchmark vs one thesis tuning",
                    "value": simulations / wall, "unit": "1/s", "baseline": single_rate,
                    "ratio": simulations / wall / single_rate,
                    "note": "the benchmark's 5-s scenarios step 5 ms, the thesis tuning's 1 ms"})
    from wmrlab.perf.machine_benchmark import figures as machine_figures

    out += machine_figures(workers, quick)
    scaling = sliced.model_copy(update={"scenarios": list(SLICE_SCENARIOS[:1])}) if quick else sliced
    return out + _scaling(scaling, workers)


def _scaling(spec: BenchmarkSpec, workers: int) -> list[dict]:
    """The same cells on `workers` processes, in this process alone (numba's threads over each batch) and
    as tasks on a Dask LocalCluster of `workers` single-threaded workers, one after the other, each with its
    processes started and the compiled loops loaded before the clock starts."""
    import numba

    pool_wall, _, _ = _timed_run(spec, workers, started=True)
    prepare_process(numba.config.NUMBA_NUM_THREADS)
    start = time.perf_counter()
    for cell in spec.cells():
        run_cell(spec, cell)
    alone = time.perf_counter() - start
    label = f"{spec.cell_count} tunings on {', '.join(spec.scenarios)}"
    out = [{"name": f"benchmark: {label}, one process of {numba.get_num_threads()} numba threads",
            "value": alone, "unit": "s", "baseline": pool_wall, "ratio": alone / pool_wall,
            "note": f"baseline: the same cells on {workers} processes of one thread"}]
    dask = _dask_run(spec, workers)
    if dask is not None:
        wall, _ = dask
        out.append({"name": f"benchmark: {label}, Dask LocalCluster of {workers} workers", "value": wall,
                    "unit": "s", "baseline": pool_wall, "ratio": wall / pool_wall,
                    "note": f"one task per cell, one thread per worker; baseline: {workers} processes. Cells "
                            "are independent tunings: W workers divide the wall time by about W while the "
                            "cells outnumber them"})
    return out
