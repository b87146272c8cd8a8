"""The scale-out benchmark's bursts on a small count, and its accounting of lost and duplicated jobs."""

from __future__ import annotations

import pytest

from tests.cluster import executor_url
from wmrlab.perf.scaleout import WARM_UP, _burst, _fresh, _queue, account
from wmrlab.db.engine import connect
from wmrlab.db.migrate import upgrade
from wmrlab.db.repositories import JobStore, RunStore
from wmrlab.jobs.execution import Invocation, execute


@pytest.fixture
def url(tmp_path) -> str:
    url = f"sqlite:///{tmp_path / 'burst.sqlite'}"
    upgrade(connect(url))
    return url


@pytest.mark.dask
def test_a_burst_on_each_executor_stores_every_job_once(url, cluster):
    for executor in ("local", executor_url(cluster)):
        _fresh(url)
        burst = _burst(url, executor, 8)
        assert (burst["lost"], burst["duplicated"]) == (0, 0) and burst["window"] > 0 and burst["held"] > 0
        assert RunStore(connect(url)).list()[1] == WARM_UP + 8


def test_the_accounting_counts_a_job_never_run_as_lost_and_a_second_attempt_as_duplicated(url):
    db = connect(url)
    jobs, runs = JobStore(db), RunStore(db)
    once, twice, never = _queue(jobs, runs, 0, 3)
    (first,) = jobs.claim("bench", 1, lease_seconds=60)
    assert execute(Invocation("simulate", first.lease, first.job.payload, url)) == "succeeded"
    (lost,) = jobs.claim("bench", 1, lease_seconds=60)
    jobs.requeue(lost.lease, "lost")
    (again,) = jobs.claim("bench", 1, lease_seconds=60)
    assert (first.job.id, again.job.id) == (once, twice) and again.lease.attempt == 2
    assert execute(Invocation("simulate", again.lease, again.job.payload, url)) == "succeeded"
    result = account(jobs, runs, [once, twice, never])
    assert (result["lost"], result["duplicated"]) == (1, 1) and result["window"] > 0
    _fresh(url)
    assert jobs.counts() == {} and runs.list()[1] == 0
