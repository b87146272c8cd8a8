from __future__ import annotations

import pytest

from tests.databases import backend_params, fresh_database
from wmrlab.db import Database


@pytest.fixture(params=backend_params())
def backend(request) -> str:
    return request.param


@pytest.fixture
def db(backend, tmp_path) -> Database:
    """A migrated database on each backend."""
    with fresh_database(backend, tmp_path) as url:
        database = Database(url)
        yield database
        database.dispose()
