from __future__ import annotations

import pytest

from wmrlab.db import Database
from wmrlab.db.migrate import upgrade


@pytest.fixture
def db(tmp_path) -> Database:
    database = Database(f"sqlite:///{tmp_path / 'wmrlab.sqlite'}")
    upgrade(database)
    yield database
    database.dispose()
