"""Storage used by each client: the bytes of the time series its jobs stored (a run belongs to the client whose
job stored it; a run reused by another job counts once, for its first)."""

from __future__ import annotations

from dataclasses import dataclass

from sqlalchemy import func, select

from wmrlab.db.engine import Database
from wmrlab.db.models import Job, Run, RunSeries


@dataclass(frozen=True)
class ClientUsage:
    client: str
    runs: int
    series_bytes: int


class UsageStore:
    def __init__(self, db: Database):
        self.db = db

    def _query(self):
        client = func.coalesce(Job.client, "")
        return (select(client.label("client"), func.count(RunSeries.run_id),
                       func.coalesce(func.sum(func.length(RunSeries.data)), 0))
                .select_from(RunSeries).join(Run, Run.id == RunSeries.run_id).join(Job, Job.id == Run.job_id)
                .group_by(client))

    def by_client(self) -> list[ClientUsage]:
        """Every client's usage, the largest first ("" for jobs submitted before clients were recorded)."""
        with self.db.read() as session:
            rows = session.execute(self._query()).all()
        return sorted((ClientUsage(c, int(n), int(b)) for c, n, b in rows), key=lambda u: -u.series_bytes)

    def of(self, client: str) -> ClientUsage:
        with self.db.read() as session:
            row = session.execute(self._query().where(Job.client == client)).one_or_none()
        return ClientUsage(client, int(row[1]), int(row[2])) if row else ClientUsage(client, 0, 0)
