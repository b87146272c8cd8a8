"""Alembic environment: batch mode (SQLite rebuilds tables for ALTER); the same scripts run on PostgreSQL."""

from __future__ import annotations

from alembic import context

from wmrlab.db.engine import Database
from wmrlab.db.models import Base
from wmrlab.db.models.base import UTCDateTime

config = context.config
target_metadata = Base.metadata


def render_item(type_: str, obj, autogen_context):
    """Migrations spell column types in plain SQLAlchemy, independent of wmrlab's Python-side types."""
    if type_ == "type" and isinstance(obj, UTCDateTime):
        return "sa.DateTime()"
    return False


def run_offline() -> None:
    context.configure(url=config.get_main_option("sqlalchemy.url"), target_metadata=target_metadata,
                      literal_binds=True, render_as_batch=True, render_item=render_item)
    with context.begin_transaction():
        context.run_migrations()


def run_online() -> None:
    db = config.attributes.get("database") or Database(config.get_main_option("sqlalchemy.url"))
    with db.engine.connect() as connection:
        # A batch migration rebuilds a table (copy, drop, rename); with foreign keys enforced, the drop would
        # cascade into the tables that reference it. The pragma only takes effect outside a transaction.
        raw = connection.connection.driver_connection if db.is_sqlite else None
        if raw is not None:
            raw.execute("PRAGMA foreign_keys=OFF")
        try:
            context.configure(connection=connection, target_metadata=target_metadata, render_as_batch=True,
                              render_item=render_item)
            with context.begin_transaction():
                context.run_migrations()
            connection.commit()
        finally:
            if raw is not None:
                raw.execute("PRAGMA foreign_keys=ON")


if context.is_offline_mode():
    run_offline()
else:
    run_online()
