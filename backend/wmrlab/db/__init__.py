"""Storage: SQLAlchemy models, engines and sessions, repositories and schema migrations."""

from wmrlab.db.engine import Database, connect

__all__ = ["Database", "connect"]
