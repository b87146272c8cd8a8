"""The schema objects the migrations create, and what a database holds beyond them (or lacks).

A trigger, view or virtual table that no migration made runs code of someone else's whenever wmrlab writes or
reads (a trigger that re-inserts revoked tokens defeats `wmrlab token revoke`). A SQLite file is compared
exactly, object by object and statement by statement, with a fresh database migrated to the same revision,
read with `trusted_schema` off so that nothing in it runs while it is looked at. On PostgreSQL, the triggers,
views, rules and functions of the schema and the tables no migration names are reported.
"""

from __future__ import annotations

import functools
import logging
import re
import sqlite3
import tempfile
from dataclasses import dataclass
from pathlib import Path

from sqlalchemy import text

from wmrlab.db.engine import Database
from wmrlab.db.errors import SchemaError

# (type, name, table, CREATE statement with whitespace collapsed)
SchemaObject = tuple[str, str, str, str]


@dataclass(frozen=True)
class SchemaDifference:
    """Objects a database holds that no migration created (`foreign`), and those it lacks (`missing`)."""

    foreign: tuple[str, ...]
    missing: tuple[str, ...]

    def __bool__(self) -> bool:
        return bool(self.foreign or self.missing)

    def describe(self) -> str:
        parts = []
        if self.foreign:
            parts.append(f"schema objects no wmrlab migration creates: {', '.join(self.foreign)}")
        if self.missing:
            parts.append(f"missing schema objects: {', '.join(self.missing)}")
        return "; ".join(parts)


def open_untrusted(path: Path) -> sqlite3.Connection:
    """A read-only connection to a SQLite file of unknown origin: `trusted_schema` off, so no function of
    its schema with side effects runs, and no writes."""
    connection = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    connection.execute("PRAGMA trusted_schema=OFF")
    return connection


_CONSTRAINT = re.compile(r"(CONSTRAINT|PRIMARY\s+KEY|UNIQUE|CHECK|FOREIGN\s+KEY)\b", re.IGNORECASE)


def _top_level_items(body: str) -> list[str]:
    """`body` split at the commas outside parentheses and quotes."""
    items, depth, quote, start = [], 0, "", 0
    for i, char in enumerate(body):
        if quote:
            quote = "" if char == quote else quote
        elif char in "'\"`[":
            quote = "]" if char == "[" else char
        elif char == "(":
            depth += 1
        elif char == ")":
            depth -= 1
        elif char == "," and depth == 0:
            items.append(body[start:i].strip())
            start = i + 1
    return [*items, body[start:].strip()]


def normalised_statement(sql: str | None) -> str:
    """A CREATE statement with whitespace collapsed and, for a table, its table constraints in sorted order
    (a rebuilt table lists them in no fixed order); its columns keep theirs."""
    sql = " ".join((sql or "").split())
    if not sql.upper().startswith("CREATE TABLE") or "(" not in sql or not sql.endswith(")"):
        return sql
    head, body = sql[:sql.index("(")], sql[sql.index("(") + 1:-1]
    items = _top_level_items(body)
    columns = [item for item in items if not _CONSTRAINT.match(item)]
    constraints = sorted(item for item in items if _CONSTRAINT.match(item))
    return f"{head}({', '.join(columns + constraints)})"


def sqlite_objects(connection: sqlite3.Connection) -> frozenset[SchemaObject]:
    """Every object of the main schema but SQLite's planner statistics (`sqlite_stat*`)."""
    rows = connection.execute("SELECT type, name, tbl_name, sql FROM sqlite_master "
                              "WHERE name NOT LIKE 'sqlite_stat%'").fetchall()
    return frozenset((kind, name, table, normalised_statement(sql)) for kind, name, table, sql in rows)


@functools.cache
def expected_sqlite_objects(revision: str) -> frozenset[SchemaObject]:
    """The objects of a fresh SQLite database migrated to `revision` (computed once per process)."""
    from wmrlab.db.migrate import upgrade

    with tempfile.TemporaryDirectory() as directory:
        path = Path(directory) / "expected.sqlite"
        database = Database(f"sqlite:///{path}")
        alembic = logging.getLogger("alembic")
        level = alembic.level
        alembic.setLevel(logging.WARNING)  # a scratch database's migrations are no news to the log
        try:
            upgrade(database, revision)
        finally:
            alembic.setLevel(level)
            database.dispose()
        connection = open_untrusted(path)
        try:
            return sqlite_objects(connection)
        finally:
            connection.close()


def _label(item: SchemaObject) -> str:
    kind, name, table, _ = item
    return f"{kind} {name}" + (f" (on {table})" if table != name else "")


def sqlite_difference(connection: sqlite3.Connection, revision: str) -> SchemaDifference:
    """How the SQLite schema behind `connection` differs from the migrations' at `revision`; an object whose
    statement differs counts as foreign (and its expected form as missing)."""
    actual, expected = sqlite_objects(connection), expected_sqlite_objects(revision)
    return SchemaDifference(tuple(sorted(_label(o) for o in actual - expected)),
                            tuple(sorted(_label(o) for o in expected - actual)))


_POSTGRES_OBJECTS = """
SELECT 'trigger ' || t.tgname || ' (on ' || c.relname || ')' FROM pg_trigger t
  JOIN pg_class c ON c.oid = t.tgrelid
  WHERE NOT t.tgisinternal AND c.relnamespace = current_schema()::regnamespace
UNION ALL SELECT 'view ' || viewname FROM pg_views WHERE schemaname = current_schema()
UNION ALL SELECT 'materialized view ' || matviewname FROM pg_matviews WHERE schemaname = current_schema()
UNION ALL SELECT 'rule ' || rulename || ' (on ' || tablename || ')' FROM pg_rules
  WHERE schemaname = current_schema() AND rulename <> '_RETURN'
UNION ALL SELECT 'function ' || proname FROM pg_proc WHERE pronamespace = current_schema()::regnamespace
UNION ALL SELECT 'table ' || tablename FROM pg_tables WHERE schemaname = current_schema()
"""


def postgres_foreign(db: Database, revision: str) -> SchemaDifference:
    """The triggers, views, rules, functions and unknown tables of a PostgreSQL database's schema."""
    tables = {name for kind, name, _, _ in expected_sqlite_objects(revision) if kind == "table"}
    with db.engine.connect() as connection:
        found = [label for (label,) in connection.execute(text(_POSTGRES_OBJECTS))]
    return SchemaDifference(tuple(sorted(label for label in found
                                         if not (label.startswith("table ") and label[6:] in tables))), ())


def schema_difference(db: Database, revision: str) -> SchemaDifference:
    """`db`'s schema objects against those the migrations create at `revision`."""
    if not db.is_sqlite:
        return postgres_foreign(db, revision)
    from wmrlab.db.engine import sqlite_file

    path = sqlite_file(db.url)
    if path is None:
        raise SchemaError(f"{db.describe()}: an in-memory database has no file to compare")
    connection = open_untrusted(path)
    try:
        return sqlite_difference(connection, revision)
    finally:
        connection.close()


def require_migrations_schema(db: Database, revision: str, refused: str) -> None:
    """Raise SchemaError unless `db`'s schema objects are exactly those the migrations create at `revision`.

    Parameters
    ----------
    db
        The database about to be served or worked on.
    revision
        Its schema revision (checked current already).
    refused
        What is refused, for the message ("serving it", "running its jobs").
    """
    from wmrlab.db.engine import sqlite_file

    if db.is_sqlite and sqlite_file(db.url) is None:
        return  # in memory: this process's own, no one else's objects in it
    difference = schema_difference(db, revision)
    if difference:
        raise SchemaError(f"{db.describe()}: schema revision {revision}, but {difference.describe()}; {refused} "
                          "is refused: restore a trusted backup (`wmrlab db restore`) or remove them, then check it "
                          f"with `wmrlab db check --db {db.describe()}`")
