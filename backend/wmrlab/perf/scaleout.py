"""Scale-out figures: the same burst of simulation jobs through the local process pool and through a Dask
cluster of two worker processes on this machine, the dispatcher in this process and a temporary SQLite file
as the record (or, with WMRLAB_BENCH_POSTGRES_URL naming a server and a role that may create databases, also
a temporary PostgreSQL database).

For each executor: throughput over the measured jobs (claim of the first to the stored result of the last,
from the jobs' own timestamps; a few warm-up jobs run first), the per-job overhead (slot-seconds per job
minus the computation alone), the median time a job holds its slot, and the count of jobs lost (not
succeeded, or not exactly one run) and duplicated (runs beyond one per job, attempts beyond one). Baselines:
the simulation plus packing its series, timed in this process; the ideal throughput is slots / that time.
On two cores the cluster is not faster: the figures show what it costs per job, and that it is correct.

Slow (two bursts of 1,000 jobs): `wmrlab bench --only scaleout` runs it; a plain `wmrlab bench` does not.
"""

from __future__ import annotations

import os
import statistics
import tempfile
import time
import uuid
from contextlib import contextmanager
from pathlib import Path

from wmrlab.perf.service import simulate_and_pack_seconds
from wmrlab.core.controllers import bsc_npid

SCENARIO = {"controller": bsc_npid.CONTROLLER.name, "duration": 5.0}
WARM_UP = 20
SLOTS = 2  # pool processes, and Dask workers of one thread each


def _queue(jobs, runs, first: int, count: int) -> list[int]:
    from wmrlab.db.job_states import JobKind
    from wmrlab.jobs.submission import Labels, simulate_payload, simulation_specs, submit

    ids = []
    for i in range(first, first + count):
        scenario = {**SCENARIO, "initial_pose": [1e-4 * i, 0.0, 0.0]}
        payload = simulate_payload(simulation_specs(scenario), Labels(tags=["scaleout"]))
        ids.append(submit(jobs, runs, JobKind.SIMULATE, payload, max_attempts=3)[0].id)
    return ids


def _burst(db_url: str, executor_name: str, count: int) -> dict:
    """Queue warm-up and measured jobs, dispatch them on the executor, return what the database recorded."""
    from wmrlab.db.engine import connect
    from wmrlab.db.job_states import FINISHED
    from wmrlab.db.repositories import JobStore, RunStore
    from wmrlab.jobs.dispatcher import Dispatcher
    from wmrlab.jobs.executor import make_executor
    from wmrlab.settings import Settings

    db = connect(db_url)
    jobs, runs = JobStore(db), RunStore(db)
    settings = Settings(database_url=db_url, workers=SLOTS, executor=executor_name, log_level="warning")
    _queue(jobs, runs, 0, WARM_UP)
    measured = _queue(jobs, runs, WARM_UP, count)
    executor = make_executor(settings.executor, SLOTS, settings.numba_threads())
    dispatcher = Dispatcher(db, executor, settings).start()
    try:
        deadline = time.monotonic() + 60 + count * 1.0
        while time.monotonic() < deadline:
            counts = jobs.counts()
            if sum(counts.get(s, 0) for s in FINISHED) >= WARM_UP + count:
                break
            time.sleep(0.2)
    finally:
        dispatcher.stop()
    return {**account(jobs, runs, measured), "describe": executor.describe()}


def account(jobs, runs, measured: list[int]) -> dict:
    """What the database recorded of the measured jobs: the window from the first claim to the last stored
    result, the median time a job held its slot, the jobs lost and the executions duplicated."""
    from wmrlab.db.repositories import RunFilter

    records = [jobs.get(i) for i in measured]
    wanted = set(measured)
    by_job: dict[int, int] = {}
    offset = 0
    while True:  # every stored run of the measured jobs, page by page
        page, total = runs.list(RunFilter(tag="scaleout"), sort="id", limit=500, offset=offset)
        for run in page:
            if run.job_id in wanted:
                by_job[run.job_id] = by_job.get(run.job_id, 0) + 1
        offset += len(page)
        if not page or offset >= total:
            break
    ok = [r for r in records if r.status == "succeeded" and len(r.run_ids) == 1 and by_job.get(r.id) == 1]
    window = (max(r.finished_at for r in ok) - min(r.started_at for r in ok)).total_seconds() if ok else float("nan")
    return {
        "window": window,
        "held": statistics.median((r.finished_at - r.started_at).total_seconds() for r in ok) if ok else float("nan"),
        "lost": len(records) - len(ok),
        "duplicated": sum(n - 1 for n in by_job.values()) + sum(max(0, r.attempts - 1) for r in records),
    }


@contextmanager
def _dask_cluster():
    import logging

    from distributed import LocalCluster

    cluster = LocalCluster(n_workers=SLOTS, threads_per_worker=1, processes=True, dashboard_address=None,
                           silence_logs=logging.ERROR)
    try:
        yield cluster.scheduler_address.replace("tcp://", "dask://", 1)
    finally:
        cluster.close(timeout=30)


@contextmanager
def _databases(directory: Path):
    """(label, URL) of each database to run on: a temporary SQLite file, and PostgreSQL when a server is named."""
    from wmrlab.db.engine import connect
    from wmrlab.db.migrate import upgrade

    made = [("SQLite", f"sqlite:///{directory / 'scaleout.sqlite'}")]
    admin_url = os.environ.get("WMRLAB_BENCH_POSTGRES_URL")
    admin = None
    if admin_url:
        from sqlalchemy import create_engine, text
        from sqlalchemy.engine import make_url
        from sqlalchemy.pool import NullPool

        admin = create_engine(admin_url, isolation_level="AUTOCOMMIT", poolclass=NullPool)
        name = f"wmrlab_bench_{uuid.uuid4().hex[:10]}"
        with admin.connect() as connection:
            connection.execute(text(f'CREATE DATABASE "{name}"'))
        made.append(("PostgreSQL", make_url(admin_url).set(database=name).render_as_string(hide_password=False)))
    try:
        for _, url in made:
            upgrade(connect(url))
        yield made
    finally:
        if admin is not None:
            for _, url in made[1:]:
                connect(url).dispose()
                with admin.connect() as connection:
                    connection.execute(text(f'DROP DATABASE IF EXISTS "{url.rsplit("/", 1)[1]}" WITH (FORCE)'))
            admin.dispose()


def _fresh(url: str) -> None:
    """Empty the jobs and runs of the previous burst (same schema, same database)."""
    from sqlalchemy import delete

    from wmrlab.db.engine import connect
    from wmrlab.db.models import Job, JobEvent, Run, RunDocument, RunSeries, RunTag, Scenario

    with connect(url).write() as session:
        for table in (RunSeries, RunDocument, RunTag, Run, Scenario, JobEvent, Job):
            session.execute(delete(table))


def figures(quick: bool = False) -> list[dict]:
    count = 200 if quick else 1000
    compute = simulate_and_pack_seconds(SCENARIO, 20)
    out = []
    with tempfile.TemporaryDirectory(prefix="wmrlab-scaleout-") as directory, \
            _databases(Path(directory)) as databases, _dask_cluster() as cluster:
        for label, url in databases:
            for executor_label, executor in (("local pool", "local"), ("Dask cluster", cluster)):
                _fresh(url)
                burst = _burst(url, executor, count)
                name = f"scaleout: {count} 5-s simulation jobs, {executor_label} of {SLOTS}, {label}"
                throughput = count / burst["window"]
                overhead = SLOTS * burst["window"] / count - compute
                out.append({"name": f"{name}: throughput", "value": throughput, "unit": "jobs/s",
                            "baseline": SLOTS / compute, "ratio": throughput * compute / SLOTS,
                            "note": f"{burst['describe']}; baseline: {SLOTS} slots / (simulate + pack "
                                    "in-process)"})
                out.append({"name": f"{name}: overhead per job", "value": overhead * 1e3, "unit": "ms",
                            "baseline": compute * 1e3, "ratio": overhead / compute,
                            "note": f"slot-seconds per job minus the computation; median slot held "
                                    f"{burst['held'] * 1e3:.1f} ms from claim to stored run"})
                out.append({"name": f"{name}: lost / duplicated", "value": f"{burst['lost']} / {burst['duplicated']}",
                            "unit": "jobs", "note": "lost: not succeeded with exactly one run; duplicated: "
                                                    "runs beyond one per job plus attempts beyond the first"})
    return out
