"""Engines and sessions: short transactions, and on SQLite WAL, a busy timeout and `BEGIN IMMEDIATE` for writes.

This module is the one place that knows SQLite's quirks; everything else speaks portable SQLAlchemy.
"""

from __future__ import annotations

import os
import sqlite3
import threading
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path

from sqlalchemy import Engine, create_engine, event, func, select
from sqlalchemy.engine import make_url
from sqlalchemy.exc import DBAPIError
from sqlalchemy.orm import Session, sessionmaker

from wmrlab.db.errors import MissingDatabaseError
from wmrlab.errors import WmrlabError

_BEGIN_OPTION = "wmrlab_begin"


class Database:
    """One database: `read()` for queries, `write()` for a transaction that takes the write lock up front.

    On SQLite a deferred transaction that later writes can fail with "database is locked" without waiting
    (its lock upgrade cannot be retried); `BEGIN IMMEDIATE` waits for the lock under the busy timeout instead.
    """

    def __init__(self, url: str, busy_timeout: float = 60.0):
        self.url = url
        self.busy_timeout = busy_timeout
        self.engine = _make_engine(url, busy_timeout)
        self.dialect = self.engine.dialect.name
        writer = self.engine.execution_options(**{_BEGIN_OPTION: "IMMEDIATE"}) if self.is_sqlite else self.engine
        self._reads = sessionmaker(self.engine, expire_on_commit=False)
        self._writes = sessionmaker(writer, expire_on_commit=False)

    @property
    def is_sqlite(self) -> bool:
        return self.dialect == "sqlite"

    @contextmanager
    def read(self) -> Iterator[Session]:
        with self._reads() as session:
            yield session

    @contextmanager
    def write(self) -> Iterator[Session]:
        """A transaction committed at the end of the block, rolled back if it raises."""
        with self._writes() as session, session.begin():
            yield session

    def write_problem(self, wait: float = 0.2) -> str | None:
        """Why a write fails now, or None: a trial write rolled back at once. A write lock held by another
        transaction for longer than `wait` seconds is not a problem (it will be released)."""
        try:
            with self.engine.connect() as connection:
                if self.is_sqlite:
                    _trial_write_sqlite(connection.connection.driver_connection, wait, self.busy_timeout)
                else:
                    with connection.begin() as transaction:
                        connection.exec_driver_sql(f"SET LOCAL lock_timeout = '{int(wait * 1000)}ms'")
                        connection.exec_driver_sql(_TRIAL_WRITE)
                        transaction.rollback()
        except (DBAPIError, sqlite3.Error) as exc:
            if _is_lock_wait(exc):
                return None
            return database_error_message(exc)
        return _disk_problem(sqlite_file(self.url))

    def read_ranges(self, column, key_column, key: int, ranges: Sequence[tuple[int, int]]) -> list[bytes]:
        """Parts, (offset, length) each, of the binary `column` (an ORM attribute) in the row whose integer
        primary key `key_column` is `key`, without reading the rest of the value: SQLite's incremental blob
        I/O, elsewhere substr(). A part beyond the value's end comes back short."""
        if self.is_sqlite:
            with self.engine.connect() as connection:
                raw = connection.connection.driver_connection
                with raw.blobopen(column.table.name, column.key, key, readonly=True) as blob:
                    out = []
                    for offset, length in ranges:
                        blob.seek(min(offset, len(blob)))
                        out.append(blob.read(length))
                    return out
        with self.read() as session:
            parts = [func.substr(column, offset + 1, length) for offset, length in ranges]
            row = session.execute(select(*parts).where(key_column == key)).one()
            return [bytes(part) for part in row]

    def dispose(self) -> None:
        self.engine.dispose()

    def describe(self) -> str:
        """The URL without its password, for logs and /api/health."""
        return make_url(self.url).render_as_string(hide_password=True)


_TRIAL_WRITE = "UPDATE alembic_version SET version_num = version_num"


def _trial_write_sqlite(raw: sqlite3.Connection, wait: float, busy_timeout: float) -> None:
    raw.execute(f"PRAGMA busy_timeout={int(wait * 1000)}")
    try:
        raw.execute("BEGIN IMMEDIATE")  # succeeds even on a read-only file; the UPDATE does not
        try:
            raw.execute(_TRIAL_WRITE)
        finally:
            raw.execute("ROLLBACK")
    finally:
        raw.execute(f"PRAGMA busy_timeout={int(busy_timeout * 1000)}")


MIN_FREE_BYTES = 1 << 20  # less room than this on the SQLite file's disk: a trial write that is rolled back
# passes, but the next commit fails with "database or disk is full"


def _disk_problem(path: Path | None) -> str | None:
    """Why the disk holding a SQLite file takes no more writes (it is full), or None. (A read-only file or disk
    already fails the trial write.)"""
    if path is None:
        return None
    try:
        disk = os.statvfs(path.parent)
    except OSError:
        return None
    free = disk.f_bavail * disk.f_frsize
    if free < MIN_FREE_BYTES:
        return f"the disk holding the database is full ({free} bytes free)"
    return None


def _is_lock_wait(exc: BaseException) -> bool:
    original = getattr(exc, "orig", exc)
    return (getattr(original, "sqlite_errorname", "") == "SQLITE_BUSY"
            or getattr(original, "sqlstate", "") == "55P03")  # PostgreSQL's lock_not_available


def database_error_message(exc: BaseException) -> str:
    """The driver's own words for a database error, on one line, without SQLAlchemy's statement and link."""
    original = getattr(exc, "orig", None) or exc
    return " ".join(str(original).split()) or type(original).__name__


def _make_engine(url: str, busy_timeout: float) -> Engine:
    parsed = make_url(url)
    if parsed.get_backend_name() != "sqlite":
        return create_engine(url, pool_pre_ping=True)
    database = parsed.database or ""
    on_disk = database and database != ":memory:" and not database.startswith("file:")
    file = Path(database).expanduser() if on_disk else None
    if file is not None:
        file.parent.mkdir(parents=True, exist_ok=True, mode=0o700)
    engine = create_engine(url, connect_args={"timeout": busy_timeout, "check_same_thread": False})

    @event.listens_for(engine, "do_connect")
    def _create_private(_dialect, _record, _args, _kwargs) -> None:
        if file is not None:
            create_private_file(file)  # before SQLite would create it with the umask's mode

    @event.listens_for(engine, "connect")
    def _on_connect(dbapi_connection, _record) -> None:
        dbapi_connection.isolation_level = None  # SQLAlchemy emits BEGIN itself (below)
        cursor = dbapi_connection.cursor()
        cursor.execute("PRAGMA journal_mode=WAL")
        cursor.execute(f"PRAGMA busy_timeout={int(busy_timeout * 1000)}")
        cursor.execute("PRAGMA synchronous=NORMAL")
        cursor.execute("PRAGMA foreign_keys=ON")
        cursor.close()

    @event.listens_for(engine, "begin")
    def _on_begin(connection) -> None:
        mode = connection.get_execution_options().get(_BEGIN_OPTION, "DEFERRED")
        connection.exec_driver_sql(f"BEGIN {mode}")

    return engine


_open: dict[tuple[int, str], Database] = {}
_open_lock = threading.Lock()


def connect(url: str, busy_timeout: float = 60.0) -> Database:
    """The process's Database for `url` (one engine and pool per process, created on first use)."""

    key = (os.getpid(), url)
    with _open_lock:
        if key not in _open:
            try:
                _open[key] = Database(url, busy_timeout)
            except Exception as exc:  # bad URL, missing driver
                raise WmrlabError(f"database {url!r}: {exc}") from None
        return _open[key]


def create_private_file(path: Path) -> None:
    """Create `path` empty with mode 0600 (its directory 0700 if missing) unless it exists, so that a database
    and the journals SQLite makes beside it (which copy its mode) are readable by their owner only."""
    path.parent.mkdir(parents=True, exist_ok=True, mode=0o700)
    try:
        os.close(os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600))
    except FileExistsError:
        pass


def sqlite_file(url: str) -> Path | None:
    """The file of a SQLite URL (None for another backend, an in-memory or a `file:` URI database)."""
    try:
        parsed = make_url(url)
    except Exception as exc:  # malformed URL
        raise WmrlabError(f"database {url!r}: not a database URL ({exc})") from None
    path = parsed.database or ""
    if parsed.get_backend_name() != "sqlite" or path in ("", ":memory:") or path.startswith("file:"):
        return None
    return Path(path).expanduser()


def connect_existing(url: str, busy_timeout: float = 60.0, *, create_with: str = "wmrlab db upgrade") -> Database:
    """`connect(url)` for reading: a SQLite file that is not there raises MissingDatabaseError, naming the URL
    and the command that creates it, instead of being created."""
    path = sqlite_file(url)
    if path is not None and not path.is_file():
        raise MissingDatabaseError(url, create_with)
    return connect(url, busy_timeout)
