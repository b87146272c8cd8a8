"""Consistent copies of a SQLite database while the service runs, and putting one back.

SQLite's online backup API copies every page under one read transaction, so the copy is the database as one
moment saw it, whatever the server and workers write meanwhile (WAL lets them go on). PostgreSQL has its own
tools (pg_dump, pg_restore), named in the errors below and in the README.
"""

from __future__ import annotations

import os
import sqlite3
from dataclasses import dataclass
from pathlib import Path

from sqlalchemy.engine import make_url

from wmrlab.db.engine import Database, create_private_file
from wmrlab.db.errors import ConflictError, SchemaError
from wmrlab.db.schema_objects import open_untrusted, sqlite_difference
from wmrlab.errors import UsageError, WmrlabError


@dataclass(frozen=True)
class BackupSummary:
    path: Path
    revision: str | None
    jobs: int
    runs: int


def _sqlite_path(db: Database, what: str) -> Path:
    if not db.is_sqlite:
        tool = "pg_dump -Fc" if what == "backup" else "pg_restore --clean --if-exists -d"
        raise UsageError(f"db {what}: {db.describe()} is PostgreSQL; use its own tools, e.g. "
                          f"`{tool} 'postgresql://…' {'> FILE' if what == 'backup' else 'FILE'}` (see the README)")
    database = make_url(db.url).database or ""
    if not database or database == ":memory:" or database.startswith("file:"):
        raise UsageError(f"db {what}: {db.describe()} is not a SQLite file")
    return Path(database).expanduser()


def summarise(path: Path) -> BackupSummary:
    """What a SQLite file holds (its schema revision, jobs and runs), read with `trusted_schema` off;
    SchemaError if it is no wmrlab database."""
    connection = open_untrusted(path)
    try:
        if connection.execute("PRAGMA integrity_check").fetchone()[0] != "ok":
            raise SchemaError(f"{path}: the SQLite file is damaged (integrity check failed)")
        revision = connection.execute("SELECT version_num FROM alembic_version").fetchone()
        jobs = connection.execute("SELECT count(*) FROM jobs").fetchone()[0]
        runs = connection.execute("SELECT count(*) FROM runs").fetchone()[0]
    except sqlite3.DatabaseError as exc:
        raise SchemaError(f"{path}: not a wmrlab database ({exc})") from None
    finally:
        connection.close()
    return BackupSummary(path, revision[0] if revision else None, jobs, runs)


def verify(path: Path, shown: Path) -> BackupSummary:
    """Refuse a copy that is damaged, of a schema revision this wmrlab does not know (a newer one), or that
    holds any schema object the migrations of its revision do not create (a trigger, a view, a virtual
    table, an altered table or index); `shown` is the name to give it in errors."""
    from wmrlab.db.migrate import head_revision, known_revisions

    summary = summarise(path)
    if summary.revision is None:
        raise SchemaError(f"db restore: {shown} has no wmrlab schema revision")
    if summary.revision not in known_revisions():
        raise SchemaError(f"db restore: {shown} is at schema revision {summary.revision}, newer than this "
                          f"wmrlab knows (head {head_revision()}); restore it with a newer wmrlab")
    connection = open_untrusted(path)
    try:
        difference = sqlite_difference(connection, summary.revision)
    finally:
        connection.close()
    if difference:
        raise SchemaError(f"db restore: {shown} is refused, its schema is not the one wmrlab's migrations "
                          f"create at revision {summary.revision}: {difference.describe()}")
    return BackupSummary(shown, summary.revision, summary.jobs, summary.runs)


def backup(db: Database, target: Path, *, overwrite: bool = False) -> BackupSummary:
    """Copy the database to `target` (written beside it first, then renamed: never a half-written file)."""
    source_path = _sqlite_path(db, "backup")
    if target.exists() and not overwrite:
        raise ConflictError(f"db backup: {target} exists; pass --force to replace it")
    if target.resolve() == source_path.resolve():
        raise ConflictError(f"db backup: {target} is the database itself")
    partial = target.with_name(target.name + ".partial")
    partial.unlink(missing_ok=True)
    create_private_file(partial)
    source = sqlite3.connect(source_path, timeout=db.busy_timeout)
    copy = sqlite3.connect(partial)
    try:
        source.backup(copy)  # all pages in one step: one consistent snapshot
        copy.execute("PRAGMA journal_mode=DELETE")  # one self-contained file, no -wal beside it
    finally:
        copy.close()
        source.close()
    os.replace(partial, target)
    return summarise(target)


def restore(db: Database, source: Path, *, overwrite: bool = False) -> BackupSummary:
    """Put the copy `source` in place of the database (an empty or new one, or any with `overwrite`).

    The copy is first copied beside the database and verified there (`verify`), so what is checked is what
    is put in place; the database is then locked exclusively, which fails while a server or worker has it
    open, and overwritten page by page. Ids stay monotonic: each table's AUTOINCREMENT counter is the higher
    of the copy's and the replaced database's.
    """
    target_path = _sqlite_path(db, "restore")
    if not source.is_file():
        raise WmrlabError(f"db restore: {source} does not exist")
    if not overwrite and target_path.is_file() and _holds_data(target_path):
        raise ConflictError(f"db restore: {db.describe()} already holds jobs or runs; stop the service and pass "
                            "--force to replace them with the copy")
    db.dispose()
    staged = target_path.with_name(target_path.name + ".restoring")
    staged.unlink(missing_ok=True)
    create_private_file(staged)
    try:
        original = open_untrusted(source)
        copy = sqlite3.connect(staged)
        try:
            original.backup(copy)
            copy.execute("PRAGMA journal_mode=DELETE")  # read below without a -wal beside it
        finally:
            copy.close()
            original.close()
        summary = verify(staged, source)
        create_private_file(target_path)
        target = _lock_exclusively(target_path, db)
        try:
            marks = _sequences(target)
            copy = open_untrusted(staged)
            try:
                copy.backup(target)  # under the exclusive lock: no reader sees a half-restored file
            finally:
                copy.close()
            _raise_sequences(target, marks)
            target.execute("PRAGMA journal_mode=WAL")
        finally:
            target.close()
    finally:
        for leftover in ("", "-journal", "-wal", "-shm"):
            staged.with_name(staged.name + leftover).unlink(missing_ok=True)
    return summary


def _lock_exclusively(path: Path, db: Database) -> sqlite3.Connection:
    """A connection holding `path` exclusively until it closes; ConflictError while any other connection (a
    server's, a worker's) has the database open."""
    connection = sqlite3.connect(path, timeout=1.0, isolation_level=None)
    try:
        connection.execute("PRAGMA trusted_schema=OFF")
        connection.execute("PRAGMA locking_mode=EXCLUSIVE")
        connection.execute("BEGIN EXCLUSIVE")
        connection.execute("SELECT count(*) FROM sqlite_master").fetchone()
        connection.execute("COMMIT")  # the lock stays: locking_mode is EXCLUSIVE
    except sqlite3.OperationalError as exc:
        connection.close()
        raise ConflictError(f"db restore: {db.describe()} is in use ({exc}); stop every `wmrlab serve` and "
                            "`wmrlab worker` on it first") from None
    return connection


def _sequences(connection: sqlite3.Connection) -> dict[str, int]:
    """Each table's AUTOINCREMENT counter (the highest id it ever gave)."""
    if not connection.execute("SELECT 1 FROM sqlite_master WHERE name = 'sqlite_sequence'").fetchone():
        return {}
    return dict(connection.execute("SELECT name, seq FROM sqlite_sequence"))


def _raise_sequences(connection: sqlite3.Connection, marks: dict[str, int]) -> None:
    """No id given before the restore is given again: every counter at least its mark."""
    restored = _sequences(connection)
    tables = {name for (name,) in connection.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}
    if "sqlite_sequence" not in tables:
        return
    for name, mark in marks.items():
        if name not in tables or restored.get(name, 0) >= mark:
            continue
        if name in restored:
            connection.execute("UPDATE sqlite_sequence SET seq = ? WHERE name = ?", (mark, name))
        else:
            connection.execute("INSERT INTO sqlite_sequence (name, seq) VALUES (?, ?)", (name, mark))


def _holds_data(path: Path) -> bool:
    connection = open_untrusted(path)
    try:
        tables = {name for (name,) in connection.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}
        return any(connection.execute(f"SELECT 1 FROM {t} LIMIT 1").fetchone() for t in ("jobs", "runs")
                   if t in tables)
    finally:
        connection.close()
