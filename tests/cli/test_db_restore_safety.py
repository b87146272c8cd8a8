"""A hostile backup cannot defeat revocation: `wmrlab db restore` accepts only a copy whose schema is exactly
the one the migrations create, verifies it before it replaces anything, refuses while a server uses the database,
keeps ids monotonic; `wmrlab db check` reports objects no migration made (SQLite and PostgreSQL)."""

from __future__ import annotations

import sqlite3
from pathlib import Path

import httpx
import pytest
from sqlalchemy import text

from tests.api.live import LiveServer
from tests.cli_process import run_each
from tests.cli.test_db_backup import rows, wmrlab
from tests.databases import fresh_database
from wmrlab.db import Database
from wmrlab.db.migrate import head_revision

# re-inserts every deleted token: `wmrlab token revoke` would say "revoked" and the token would go on working
RESURRECT = ("CREATE TRIGGER keep_tokens AFTER DELETE ON api_tokens BEGIN "
             "INSERT INTO api_tokens SELECT old.*; END")
KEEP_REVOKED = ("CREATE TRIGGER keep_tokens AFTER UPDATE ON api_tokens BEGIN "
                "UPDATE api_tokens SET revoked_at = NULL WHERE id = new.id; END")


def planted(path: Path, *statements: str) -> Path:
    with sqlite3.connect(path) as connection:
        for statement in statements:
            connection.execute(statement)
    return path


@pytest.fixture
def backed_up(tmp_path):
    """A database with one write token, and a backup of it (its URL, the token's secret, the backup)."""
    url = f"sqlite:///{tmp_path / 'live.sqlite'}"
    backup = tmp_path / "backup.sqlite"
    upgraded, made, backed = run_each(["db", "upgrade", "--db", url],
                                      ["token", "create", "--name", "intruder", "--scope", "write", "--db", url],
                                      ["db", "backup", str(backup), "--db", url])
    assert upgraded.returncode == made.returncode == backed.returncode == 0, (upgraded, made, backed)
    return url, made.stdout.strip().splitlines()[-1], backup


@pytest.mark.parametrize("statement", [
    RESURRECT, KEEP_REVOKED, "CREATE VIEW every_token AS SELECT * FROM api_tokens",
    "CREATE VIRTUAL TABLE notes_index USING fts5(body)", "ALTER TABLE api_tokens ADD COLUMN planted TEXT",
    "CREATE INDEX planted_index ON jobs (status, id)", "DROP INDEX ix_runs_rms_epose"],
    ids=["trigger-delete", "trigger-update", "view", "virtual-table", "extra-column", "extra-index",
         "lost-index"])
def test_a_backup_with_a_schema_of_its_own_is_refused_and_replaces_nothing(backed_up, tmp_path, statement):
    _, _, backup = backed_up
    planted(backup, statement)
    target = tmp_path / "target.sqlite"
    made = run_each(["db", "upgrade", "--db", f"sqlite:///{target}"],
                    ["token", "create", "--name", "owner", "--db", f"sqlite:///{target}"])
    assert [done.returncode for done in made] == [0, 0], made
    before = rows(target, "SELECT type, name, sql FROM sqlite_master ORDER BY name")
    restored = wmrlab("db", "restore", str(backup), "--db", f"sqlite:///{target}", "--force")
    assert restored.returncode == 1, restored.stdout
    assert "is refused, its schema is not the one wmrlab's migrations create" in restored.stderr
    assert rows(target, "SELECT type, name, sql FROM sqlite_master ORDER BY name") == before
    assert rows(target, "SELECT name FROM api_tokens") == [("owner",)]
    assert not list(tmp_path.glob("target.sqlite.restoring*"))


def test_the_trigger_attack_end_to_end_restore_refuses_and_check_names_the_trigger(backed_up, tmp_path):
    url, _, backup = backed_up
    planted(backup, RESURRECT)
    fresh = f"sqlite:///{tmp_path / 'fresh.sqlite'}"
    restored = wmrlab("db", "restore", str(backup), "--db", fresh)
    assert restored.returncode == 1 and "trigger keep_tokens (on api_tokens)" in restored.stderr
    # a database that already carries such a trigger (restored by an earlier wmrlab) is reported, not current
    checked = wmrlab("db", "check", "--db", f"sqlite:///{backup}")
    assert checked.returncode == 1 and "is current" not in checked.stdout
    assert "schema objects no wmrlab migration creates: trigger keep_tokens (on api_tokens)" in checked.stderr
    assert wmrlab("db", "check", "--db", url).returncode == 0


def test_a_backup_of_a_newer_schema_is_reported_as_newer(backed_up, tmp_path):
    _, _, backup = backed_up
    planted(backup, "UPDATE alembic_version SET version_num = '9999_from_the_future'")
    restored = wmrlab("db", "restore", str(backup), "--db", f"sqlite:///{tmp_path / 'fresh.sqlite'}")
    assert restored.returncode == 1
    assert f"9999_from_the_future, newer than this wmrlab knows (head {head_revision()})" in restored.stderr


def test_after_a_restore_ids_stay_monotonic_revocation_works_and_a_running_server_blocks_restore(backed_up,
                                                                                               tmp_path):
    url, secret, backup = backed_up
    # ids 2 and 3, given after the backup was made
    made = run_each(*(["token", "create", "--name", name, "--db", url] for name in ("second", "third")))
    assert [done.returncode for done in made] == [0, 0], made
    live = tmp_path / "live.sqlite"
    restored = wmrlab("db", "restore", str(backup), "--db", url, "--force")
    assert restored.returncode == 0, restored.stderr
    assert rows(live, "SELECT name FROM api_tokens") == [("intruder",)]
    assert wmrlab("token", "create", "--name", "after", "--db", url).returncode == 0
    assert rows(live, "SELECT id, name FROM api_tokens ORDER BY id") == [(1, "intruder"), (4, "after")]
    assert stat_mode(live) == 0o600

    server = LiveServer(url, tmp_path / "server.log", workers=1, auth="required")
    try:
        headers = {"Authorization": f"Bearer {secret}"}
        assert httpx.get(f"{server.url}/api/runs", headers=headers).status_code == 200
        refused = wmrlab("db", "restore", str(backup), "--db", url, "--force")
        assert refused.returncode == 1 and "is in use" in refused.stderr and "wmrlab serve" in refused.stderr
        assert rows(live, "SELECT id FROM api_tokens ORDER BY id") == [(1,), (4,)]  # untouched
        revoked = wmrlab("token", "revoke", "intruder", "--db", url)
        assert revoked.returncode == 0, revoked.stderr
        assert httpx.get(f"{server.url}/api/runs", headers=headers).status_code == 401
    finally:
        server.stop()


def stat_mode(path: Path) -> int:
    return path.stat().st_mode & 0o777


def test_backups_and_new_databases_are_created_0600(tmp_path):
    url = f"sqlite:///{tmp_path / 'new' / 'db.sqlite'}"
    assert wmrlab("db", "upgrade", "--db", url).returncode == 0
    assert stat_mode(tmp_path / "new") == 0o700 and stat_mode(tmp_path / "new" / "db.sqlite") == 0o600
    assert wmrlab("db", "backup", str(tmp_path / "copy.sqlite"), "--db", url).returncode == 0
    assert stat_mode(tmp_path / "copy.sqlite") == 0o600
    assert wmrlab("db", "restore", str(tmp_path / "copy.sqlite"), "--db",
                  f"sqlite:///{tmp_path / 'restored.sqlite'}").returncode == 0
    assert stat_mode(tmp_path / "restored.sqlite") == 0o600


@pytest.mark.postgresql
def test_db_check_on_postgresql_names_a_trigger_and_a_view_no_migration_made(tmp_path):
    with fresh_database("postgresql", tmp_path) as url:
        assert wmrlab("db", "check", "--db", url).returncode == 0
        database = Database(url)
        try:
            with database.engine.begin() as connection:
                connection.execute(text("CREATE FUNCTION keep_tokens() RETURNS trigger LANGUAGE plpgsql AS "
                                        "$$ BEGIN INSERT INTO api_tokens SELECT OLD.*; RETURN OLD; END $$"))
                connection.execute(text("CREATE TRIGGER keep_tokens AFTER DELETE ON api_tokens FOR EACH ROW "
                                        "EXECUTE FUNCTION keep_tokens()"))
                connection.execute(text("CREATE VIEW every_token AS SELECT * FROM api_tokens"))
        finally:
            database.dispose()
        checked = wmrlab("db", "check", "--db", url)
        assert checked.returncode == 1 and "is current" not in checked.stdout
        for name in ("trigger keep_tokens (on api_tokens)", "view every_token", "function keep_tokens"):
            assert name in checked.stderr
