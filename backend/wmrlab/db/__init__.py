"""Storage: SQLAlchemy models, engines and sessions, repositories and schema migrations, and the reads by a
selection (`selection`) that hand the reports their records (`wmrlab.records`)."""

from wmrlab.db.engine import Database, connect

__all__ = ["Database", "connect"]
