"""`wmrlab serve` and `wmrlab worker` refuse a database holding schema objects no migration created (a trigger
that re-inserts revoked tokens would run on every write), naming them and what to do, as `db restore` does."""

from __future__ import annotations

import sqlite3

import pytest
from sqlalchemy import text

from tests.api.live import free_port
from tests.cli.test_db_backup import wmrlab
from tests.cli.test_db_restore_safety import RESURRECT
from tests.databases import fresh_database
from wmrlab.db import Database
from wmrlab.db.migrate import head_revision


def refused(url: str, command: str):
    args = ["serve", "--port", str(free_port()), "--auth", "off"] if command == "serve" else ["worker", "--burst"]
    return wmrlab(*args, "--workers", "0" if command == "serve" else "1", "--db", url)


@pytest.mark.parametrize("command", ["serve", "worker"])
def test_a_planted_trigger_is_refused_with_its_name_and_the_way_out(tmp_path, command):
    path = tmp_path / "planted.sqlite"
    url = f"sqlite:///{path}"
    assert wmrlab("db", "upgrade", "--db", url).returncode == 0
    with sqlite3.connect(path) as connection:
        connection.execute(RESURRECT)
    result = refused(url, command)
    assert result.returncode == 1, result.stderr
    assert f"schema revision {head_revision()}" in result.stderr
    assert "trigger keep_tokens (on api_tokens)" in result.stderr
    assert "is refused" in result.stderr and "wmrlab db restore" in result.stderr
    assert f"wmrlab db check --db {url}" in result.stderr
    with sqlite3.connect(path) as connection:  # removing it, as the message says, makes it servable again
        connection.execute("DROP TRIGGER keep_tokens")
    assert wmrlab("db", "check", "--db", url).returncode == 0


@pytest.mark.postgresql
def test_serve_refuses_a_postgresql_database_with_a_view_of_its_tokens(tmp_path):
    with fresh_database("postgresql", tmp_path) as url:
        database = Database(url)
        try:
            with database.engine.begin() as connection:
                connection.execute(text("CREATE VIEW every_token AS SELECT * FROM api_tokens"))
        finally:
            database.dispose()
        result = refused(url, "serve")
    assert result.returncode == 1 and "view every_token" in result.stderr and "is refused" in result.stderr
