from __future__ import annotations

import pytest
from alembic.autogenerate import compare_metadata
from alembic.runtime.migration import MigrationContext
from sqlalchemy import inspect, text

from wmrlab.db import Database
from wmrlab.db.errors import SchemaError
from wmrlab.db.migrate import check_schema, current_revision, downgrade, ensure_schema, head_revision, upgrade
from wmrlab.db.models import Base


def test_upgrade_creates_the_schema_that_the_models_describe(db):
    with db.engine.connect() as connection:
        diff = compare_metadata(MigrationContext.configure(connection), Base.metadata)
    assert diff == []
    assert current_revision(db) == head_revision()


def test_sqlite_runs_in_wal_mode_with_foreign_keys(db):
    with db.engine.connect() as connection:
        assert connection.exec_driver_sql("PRAGMA journal_mode").scalar() == "wal"
        assert connection.exec_driver_sql("PRAGMA foreign_keys").scalar() == 1


def test_downgrade_to_base_and_back(db):
    downgrade(db, "base")
    assert set(inspect(db.engine).get_table_names()) == {"alembic_version"}
    upgrade(db)
    assert {"jobs", "runs", "tunings"} <= set(inspect(db.engine).get_table_names())


def test_an_empty_database_is_created_but_an_unversioned_one_is_refused(tmp_path):
    fresh = Database(f"sqlite:///{tmp_path / 'sub' / 'fresh.sqlite'}")
    assert ensure_schema(fresh) == head_revision()
    foreign = Database(f"sqlite:///{tmp_path / 'foreign.sqlite'}")
    with foreign.write() as session:
        session.execute(text("CREATE TABLE something (x INTEGER)"))
    with pytest.raises(SchemaError, match="wmrlab db upgrade"):
        ensure_schema(foreign)


def test_a_database_from_a_newer_wmrlab_is_refused(db):
    with db.write() as session:
        session.execute(text("UPDATE alembic_version SET version_num = 'ffff'"))
    with pytest.raises(SchemaError, match="newer than this wmrlab"):
        check_schema(db)
