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
    return Settings(database_url=db_url, workers=1, lease_seconds=5, heartbeat_seconds=0.2, poll_seconds=0.1)
