from __future__ import annotations

import pytest

from wmrlab.db import Database
from wmrlab.db.migrate import upgrade
from wmrlab.db.repositories import JobStore, RunStore, TuningStore
from wmrlab.settings import Settings


class Stores:
    def __init__(self, db: Database):
        self.db = db
        self.jobs = JobStore(db)
        self.runs = RunStore(db)
        self.tunings = TuningStore(db)


@pytest.fixture
def db_url(tmp_path) -> str:
    url = f"sqlite:///{tmp_path / 'wmrlab.sqlite'}"
    upgrade(Database(url))
    return url


@pytest.fixture
def stores(db_url) -> Stores:
    return Stores(Database(db_url))


@pytest.fixture
def settings(db_url) -> Settings:
    return Settings(database_url=db_url, workers=1, lease_seconds=5, heartbeat_seconds=0.2, poll_seconds=0.1)
