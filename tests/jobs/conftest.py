from __future__ import annotations

import pytest

from tests.databases import backend_params, fresh_database
from wmrlab.db import Database
from wmrlab.db.repositories import JobStore, RunStore, TuningStore
from wmrlab.settings import Settings


class Stores:
    def __init__(self, db: Database):
        self.db = db
        self.jobs = JobStore(db)
        self.runs = RunStore(db)
        self.tunings = TuningStore(db)


@pytest.fixture(params=backend_params())
def backend(request) -> str:
    return request.param


@pytest.fixture
def db_url(backend, tmp_path) -> str:
    """A migrated database on each backend (SQLite file, PostgreSQL database)."""
    with fresh_database(backend, tmp_path) as url:
        yield url


@pytest.fixture
def stores(db_url) -> Stores:
    return Stores(Database(db_url))


@pytest.fixture
def settings(db_url) -> Settings:
    """A quick heartbeat and poll, and a cancel grace a loaded machine cannot outlast: a cancelled tuning,
    campaign or benchmark stops by itself, keeping what it finished, before the dispatcher would end it (that
    path has tests of its own, tests/jobs/test_recovery.py)."""
    return Settings(database_url=db_url, workers=1, lease_seconds=5, heartbeat_seconds=0.2, poll_seconds=0.1,
                    cancel_grace_seconds=60)


@pytest.fixture(params=["local", pytest.param("dask", marks=pytest.mark.dask)])
def executor(request):
    """Where the dispatcher runs jobs: a local pool of one process, or the session's Dask LocalCluster."""
    from wmrlab.jobs.executor import make_executor

    name = "local"
    if request.param == "dask":
        from tests.cluster import executor_url

        name = executor_url(request.getfixturevalue("cluster"))
    executor = make_executor(name, workers=1, numba_threads=1)
    yield executor
    executor.shutdown()
