"""Jobs on a Dask LocalCluster with real worker processes: slots, a tuning's batches fanned out to the workers,
duplicate and lost executions, a worker killed mid-job, cancellation."""

from __future__ import annotations

import socket
import time

import pytest
from distributed import Client, Future, get_task_stream

from tests.cluster import executor_url, kill_worker_running, wait_for_workers
from tests.jobs.helpers import small_tuning, submit_simulation, submit_tuning, wait_for
from wmrlab.errors import WmrlabError
from wmrlab.jobs.dask_executor import DaskExecutor, run_on_cluster
from wmrlab.jobs.dispatcher import Dispatcher
from wmrlab.jobs.execution import Invocation
from wmrlab.jobs.executor import make_executor
from wmrlab.settings.cluster_address import parse_executor
from wmrlab.tuning import TuningSpec, run_tuning

pytestmark = pytest.mark.dask

# long enough (a few seconds) that a worker can be killed while it runs, even on a loaded machine
LONG_TUNING = small_tuning(generations=60, duration=2.0, population=20)


def generations_seen(stores, job_id: int) -> int:
    return sum(e.event == "generation" for e in stores.jobs.events_after(job_id))


@pytest.fixture
def on_cluster(stores, settings, cluster):
    """A dispatcher sending jobs to the cluster, tuning batches of >= 10 gain sets in chunks of 5."""
    executor = make_executor(executor_url(cluster, batch_rows=10, chunk_rows=5), workers=1, numba_threads=1)
    dispatcher = Dispatcher(stores.db, executor, settings).start()
    yield dispatcher
    dispatcher.stop(grace=0)


def test_slots_follow_the_clusters_worker_threads_unless_fixed(cluster):
    following = make_executor(executor_url(cluster), workers=1, numba_threads=1)
    fixed = make_executor(executor_url(cluster, slots=5), workers=1, numba_threads=1)
    try:
        assert following.slots == sum(w.nthreads for w in cluster.scheduler.workers.values()) == 2
        assert fixed.slots == 5
    finally:
        following.shutdown()
        fixed.shutdown()


def test_a_scheduler_that_does_not_answer_is_one_error_naming_it():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    executor = DaskExecutor(parse_executor(f"dask://127.0.0.1:{port}"), connect_timeout=1)
    with pytest.raises(WmrlabError, match=f"no Dask scheduler answers at tcp://127.0.0.1:{port}"):
        executor.warm()


def test_a_tuning_fans_its_batches_out_to_the_workers_and_matches_the_tuning_run_here(stores, cluster, on_cluster):
    spec = small_tuning(generations=4, duration=0.5, population=16)
    with Client(cluster, set_as_default=False) as client, get_task_stream(client=client) as stream:
        done = wait_for(stores, submit_tuning(stores, spec).id, timeout=120)
    assert done.status == "succeeded", done.error
    chunks = [t for t in stream.data if str(t["key"]).startswith("wmrlab-population-chunk")]
    assert len({t["worker"] for t in chunks}) == 2  # both workers evaluated chunks
    here = run_tuning(TuningSpec.parse(spec))
    stored = stores.tunings.get(done.tuning_id)
    assert stored.best_gains == here.best_gains and stored.best_objective == here.best_objective
    assert [(g.best, g.mean, g.worst, g.best_gains) for g in stored.history] == \
        [(r.best, r.mean, r.worst, r.best_gains) for r in here.history]


def test_one_attempt_run_twice_at_once_is_stored_once(stores, cluster):
    """What the scheduler does when it believes a worker lost: the same task, the same lease, run again."""
    job = submit_simulation(stores, {"duration": 2.0}, controllers=["bsc", "bsc_pid", "bsc_npid"])
    (claimed,) = stores.jobs.claim("test-dispatcher", 1, lease_seconds=60)
    invocation = Invocation("simulate", claimed.lease, claimed.job.payload, stores.db.url)
    address = parse_executor(executor_url(cluster))
    with Client(cluster, set_as_default=False) as client:
        twice = [client.submit(run_on_cluster, invocation, address, key=f"twice-{job.id}-{i}", pure=False)
                 for i in range(2)]
        outcomes = sorted(client.gather(twice))
    assert outcomes == ["fenced", "succeeded"]
    done = stores.jobs.get(job.id)
    assert done.status == "succeeded" and len(done.run_ids) == 3
    assert stores.runs.list()[1] == 3


def test_a_worker_killed_mid_job_leaves_every_job_completed_once(stores, cluster, on_cluster):
    tuning = submit_tuning(stores, LONG_TUNING)
    sims = [submit_simulation(stores, {"controller": "bsc_npid", "duration": 1.0, "initial_pose": [0.1 * i, 0, 0]})
            for i in range(6)]
    on_cluster.wake()
    wait_for(stores, tuning.id, timeout=120, until=lambda j: generations_seen(stores, j.id) >= 2)
    killed = kill_worker_running(cluster, f"wmrlab-job-{tuning.id}-")
    jobs = [wait_for(stores, j.id, timeout=180) for j in [tuning, *sims]]
    assert [j.status for j in jobs] == ["succeeded"] * 7, [j.error for j in jobs]
    assert all(len(j.run_ids) == 1 for j in jobs)
    runs, total = stores.runs.list(limit=100)
    assert total == 7 and sorted(r.job_id for r in runs) == sorted(j.id for j in jobs)
    # the scheduler ran the task again on a live worker under the same lease; its history is the rerun's
    assert jobs[0].attempts == 1
    assert [g.generation for g in stores.tunings.get(jobs[0].tuning_id).history] == list(range(61))
    wait_for_workers(cluster)
    assert killed not in [n.pid for n in cluster.workers.values()]


def test_a_task_the_cluster_drops_is_requeued_and_its_late_writes_are_fenced_out(stores, cluster, on_cluster):
    job = submit_tuning(stores, LONG_TUNING)
    wait_for(stores, job.id, timeout=120, until=lambda j: generations_seen(stores, j.id) >= 2)
    (key,) = on_cluster.executor.running_keys()
    with Client(cluster, set_as_default=False) as other:
        other.cancel([Future(key, client=other)], force=True)  # still running on its worker: Dask cannot stop it
    done = wait_for(stores, job.id, timeout=180)
    assert done.status == "succeeded" and done.attempts == 2, done.error
    assert len(done.run_ids) == 1 and stores.runs.list()[1] == 1
    time.sleep(1.0)  # the dropped task keeps computing; nothing it writes lands
    assert [g.generation for g in stores.tunings.get(done.tuning_id).history] == list(range(61))
    assert stores.runs.list()[1] == 1


def test_a_running_tuning_on_the_cluster_stops_at_its_next_generation_when_cancelled(stores, on_cluster):
    job = submit_tuning(stores, small_tuning(generations=200, duration=1.0, population=12))
    wait_for(stores, job.id, timeout=120, until=lambda j: generations_seen(stores, j.id) >= 2)
    stores.jobs.request_cancel(job.id)
    done = wait_for(stores, job.id, timeout=30)
    assert done.status == "cancelled"
    tuning = stores.tunings.get(done.tuning_id)
    assert tuning.stopped_by == "cancelled" and 2 <= len(tuning.history) < 200
    assert stores.runs.list()[1] == 0


def test_a_cancelled_simulation_on_the_cluster_has_its_future_cancelled_and_frees_the_slot(stores, on_cluster):
    long = submit_simulation(stores, {"controller": "bsc", "duration": 1000.0}, controllers=[
        "bsc", "bsc_pid", "bsc_npid", "sliding_mode", "feedback_linearization", "linear_feedback"])
    # its first controller done: the job is inside a later one, with about a second of computation left before
    # the last (it checks for a cancel between controllers, so a cancel must reach it before then)
    wait_for(stores, long.id, timeout=120, until=lambda j: j.progress > 0)
    executor = on_cluster.executor
    deadline = time.monotonic() + 60
    while not executor.running_keys():
        assert time.monotonic() < deadline
        time.sleep(0.02)
    (key,) = executor.running_keys()
    client = executor._connected()
    cancelled_keys: list[str] = []
    cancel = client.cancel

    def recorded_cancel(futures, *args, **kwargs):
        cancelled_keys.extend(f.key for f in futures)
        return cancel(futures, *args, **kwargs)

    client.cancel = recorded_cancel
    cancelled_at = time.monotonic()
    stores.jobs.request_cancel(long.id)
    on_cluster.cancel_requested()
    assert wait_for(stores, long.id, timeout=10).status == "cancelled"
    while on_cluster.busy or executor.running_keys():
        assert time.monotonic() - cancelled_at < 1.5, (on_cluster.busy, executor.running_keys())
        time.sleep(0.02)
    assert cancelled_keys == [key]  # the job's future was cancelled on the cluster
    assert stores.runs.list()[1] == 0  # its late result, if any, is fenced out
