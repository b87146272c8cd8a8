"""Test databases on both backends: a SQLite file in a temporary directory, or a PostgreSQL database of its own
on the server named by WMRLAB_TEST_POSTGRES_URL (`.ci/run` starts one and always sets the variable).

Every database is a test's (or a module's) own: SQLite files live in pytest's per-worker temporary directory, and
PostgreSQL databases are named after the test process and its pytest-xdist worker, so that parallel workers
never share one.

PostgreSQL tests are skipped only when the variable is unset outside CI; under CI an unset variable or a server
that does not answer fails them.
"""

from __future__ import annotations

import os
import uuid
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import pytest
from sqlalchemy import create_engine, text
from sqlalchemy.engine import make_url
from sqlalchemy.pool import NullPool

from wmrlab.db import Database
from wmrlab.db.migrate import upgrade

POSTGRES_URL_VARIABLE = "WMRLAB_TEST_POSTGRES_URL"
BACKENDS = ("sqlite", "postgresql")


def backend_params() -> list:
    """`params=` of a fixture that runs its tests on each backend (ids sqlite / postgresql)."""
    return [pytest.param(name, id=name, marks=getattr(pytest.mark, name)) for name in BACKENDS]


class PostgresServer:
    """Creates and drops uniquely named databases through the role of WMRLAB_TEST_POSTGRES_URL (CREATEDB)."""

    def __init__(self, url: str):
        self.url = make_url(url)
        self._admin = create_engine(self.url, isolation_level="AUTOCOMMIT", poolclass=NullPool)
        with self._admin.connect() as connection:
            self.version = connection.execute(text("SHOW server_version")).scalar()
            names = connection.execute(text("SELECT datname FROM pg_database WHERE datname LIKE 'wmrlab_test_%'"))
            stale = [n for (n,) in names if not _process_alive(n.split("_")[2])]
        for name in stale:  # left by a test process that was killed
            with self._admin.connect() as connection:
                connection.execute(text(f'DROP DATABASE IF EXISTS "{name}" WITH (FORCE)'))

    def create(self) -> str:
        # The pid first (the stale check above reads it), then the pytest-xdist worker ("gw0", "main" without).
        worker = os.environ.get("PYTEST_XDIST_WORKER", "main")
        name = f"wmrlab_test_{os.getpid()}_{worker}_{uuid.uuid4().hex[:12]}"
        with self._admin.connect() as connection:
            connection.execute(text(f'CREATE DATABASE "{name}"'))
        return self.url.set(database=name).render_as_string(hide_password=False)

    def drop(self, url: str) -> None:
        """Drop a database, ending the sessions still connected to it (pool and cluster processes)."""
        from wmrlab.db.engine import connect

        connect(url).dispose()
        name = make_url(url).database
        with self._admin.connect() as connection:
            connection.execute(text(f'DROP DATABASE IF EXISTS "{name}" WITH (FORCE)'))

    def close(self) -> None:
        self._admin.dispose()


def _process_alive(pid: str) -> bool:
    if not pid.isdigit():
        return True  # not one of ours: leave it
    try:
        os.kill(int(pid), 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        pass
    return True


_server: PostgresServer | None = None


def postgres_server() -> PostgresServer:
    """The test server (connected once per test process); skips, or under CI fails, when there is none."""
    global _server
    if _server is not None:
        return _server
    url = os.environ.get(POSTGRES_URL_VARIABLE)
    if not url:
        message = f"{POSTGRES_URL_VARIABLE} is not set (postgresql+psycopg://user:password@host/database)"
        if os.environ.get("CI"):
            pytest.fail(f"{message}; .ci/run starts PostgreSQL and sets it", pytrace=False)
        pytest.skip(message)
    try:
        _server = PostgresServer(url)
    except Exception as exc:  # the server must answer when the variable says it is there
        pytest.fail(f"PostgreSQL at {make_url(url).render_as_string(hide_password=True)} does not answer: {exc}",
                    pytrace=False)
    return _server


@contextmanager
def fresh_database(backend: str, directory: Path, *, migrated: bool = True) -> Iterator[str]:
    """The URL of a new, empty database on `backend` (with wmrlab's schema when `migrated`), dropped after."""
    if backend == "sqlite":
        url = f"sqlite:///{directory / f'wmrlab-{uuid.uuid4().hex[:8]}.sqlite'}"
        if migrated:
            _migrate(url)
        yield url
        return
    server = postgres_server()
    url = server.create()
    try:
        if migrated:
            _migrate(url)
        yield url
    finally:
        server.drop(url)


def _migrate(url: str) -> None:
    database = Database(url)
    try:
        upgrade(database)
    finally:
        database.dispose()
