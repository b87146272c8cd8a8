"""Schema migrations (Alembic, `db/migrations`), configured in code so they run from a checkout or a wheel."""

from __future__ import annotations

from pathlib import Path

from alembic import command
from alembic.config import Config
from alembic.runtime.migration import MigrationContext
from alembic.script import ScriptDirectory
from sqlalchemy import inspect

from wmrlab import paths
from wmrlab.db.engine import Database
from wmrlab.db.errors import SchemaError



def migrations_dir() -> Path:
    """`db/migrations` of the checkout, or the copy shipped inside the wheel."""
    directory = paths.migrations_dir()
    if not (directory / "env.py").is_file():
        raise SchemaError(f"the database migrations are missing from this installation ({directory})")
    return directory


def alembic_config(db: Database) -> Config:
    config = Config()
    config.set_main_option("script_location", str(migrations_dir()))
    config.set_main_option("sqlalchemy.url", db.url.replace("%", "%%"))
    config.attributes["database"] = db
    return config


def head_revision() -> str:
    return ScriptDirectory(str(migrations_dir())).get_current_head()


def known_revisions() -> set[str]:
    """Every schema revision this wmrlab's migrations know."""
    return {rev.revision for rev in ScriptDirectory(str(migrations_dir())).walk_revisions()}


def current_revision(db: Database) -> str | None:
    with db.engine.connect() as connection:
        return MigrationContext.configure(connection).get_current_revision()


def upgrade(db: Database, revision: str = "head") -> tuple[str | None, str | None]:
    """Bring the schema to `revision`; returns (revision before, revision after)."""
    before = current_revision(db)
    command.upgrade(alembic_config(db), revision)
    return before, current_revision(db)


def downgrade(db: Database, revision: str) -> None:
    command.downgrade(alembic_config(db), revision)


def is_empty(db: Database) -> bool:
    """No tables at all (a database file just created)."""
    return not inspect(db.engine).get_table_names()


def check_schema(db: Database) -> str:
    """The current revision if it is the head; SchemaError saying how to upgrade otherwise."""
    current, head = current_revision(db), head_revision()
    if current == head:
        return current
    if current is None:
        raise SchemaError(f"database {db.describe()} has no wmrlab schema; create it with "
                          f"`wmrlab db upgrade --db {db.describe()}`")
    if current not in known_revisions():
        raise SchemaError(f"database {db.describe()} is at schema revision {current}, newer than this "
                          f"wmrlab knows (head {head}); upgrade wmrlab")
    raise SchemaError(f"database {db.describe()} is at schema revision {current}, this wmrlab needs {head}; "
                      f"upgrade it with `wmrlab db upgrade --db {db.describe()}`")


def ensure_schema(db: Database) -> str:
    """Create the schema in an empty database, then check it (an outdated one is never upgraded silently)."""
    if is_empty(db):
        upgrade(db)
    return check_schema(db)
