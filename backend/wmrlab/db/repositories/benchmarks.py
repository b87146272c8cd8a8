"""Stored benchmarks: created with their job, each finished cell written under the job's lease as it
completes (so a restarted job resumes without redoing them), the report written at the end."""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import asdict, dataclass
from datetime import datetime
from typing import Any

from sqlalchemy import func, select
from sqlalchemy.orm import Session

from wmrlab.db.engine import Database
from wmrlab.db.errors import NotFoundError
from wmrlab.db.models import Benchmark, BenchmarkCell, utcnow


@dataclass(frozen=True)
class BenchmarkRecord:
    id: int
    job_id: int | None
    name: str | None
    spec: dict[str, Any]
    status: str
    total: int
    done: int
    report: dict[str, Any] | None
    elapsed: float | None
    created_at: datetime
    finished_at: datetime | None

    def as_dict(self) -> dict[str, Any]:
        return asdict(self)


class BenchmarkStore:
    def __init__(self, db: Database):
        self.db = db

    # -- writing ------------------------------------------------------------------------------------------
    def create(self, session: Session, *, job_id: int, name: str | None, spec: dict[str, Any], total: int) -> int:
        """The job's benchmark row, created once (a second call for the same job returns the same id)."""
        row = session.scalars(select(Benchmark).where(Benchmark.job_id == job_id)).one_or_none()
        if row is None:
            row = Benchmark(job_id=job_id, name=name, spec=spec, status="queued", total=total, created_at=utcnow())
            session.add(row)
            session.flush()
        return row.id

    def start(self, session: Session, benchmark_id: int) -> None:
        """Running (again): the cells of an earlier attempt stay and are not tuned again."""
        row = self._row(session, benchmark_id)
        row.status, row.finished_at, row.report = "running", None, None

    def add_cells(self, session: Session, benchmark_id: int, cells: Iterable[dict[str, Any]]) -> None:
        """Finished cells (CellResult.as_dict()); a cell stored already is kept as it is."""
        stored = set(session.scalars(select(BenchmarkCell.key).where(BenchmarkCell.benchmark_id == benchmark_id)))
        for cell in cells:
            key = f"{cell['controller']}|{cell['scenario']}|{cell['optimizer']}|{cell['seed']}"
            if key in stored:
                continue
            stored.add(key)
            objective = cell["best_objective"]
            session.add(BenchmarkCell(benchmark_id=benchmark_id, key=key, controller=cell["controller"],
                                      scenario=cell["scenario"], optimizer=cell["optimizer"], seed=cell["seed"],
                                      best_objective=objective if math.isfinite(objective) else None,
                                      result=cell, created_at=utcnow()))

    def finish(self, session: Session, benchmark_id: int, *, status: str, report: dict[str, Any] | None,
               elapsed: float | None) -> None:
        row = self._row(session, benchmark_id)
        row.status, row.report, row.elapsed, row.finished_at = status, report, elapsed, utcnow()

    # -- reading ------------------------------------------------------------------------------------------
    def get(self, benchmark_id: int) -> BenchmarkRecord:
        with self.db.read() as session:
            row = self._row(session, benchmark_id)
            done = session.scalar(select(func.count()).select_from(BenchmarkCell)
                                  .where(BenchmarkCell.benchmark_id == benchmark_id))
            return BenchmarkRecord(id=row.id, job_id=row.job_id, name=row.name, spec=row.spec, status=row.status,
                                   total=row.total, done=int(done or 0), report=row.report, elapsed=row.elapsed,
                                   created_at=row.created_at, finished_at=row.finished_at)

    def list(self, limit: int = 50, offset: int = 0) -> tuple[list[BenchmarkRecord], int]:
        """Newest first, without their reports (None), each with its count of finished cells."""
        with self.db.read() as session:
            total = session.scalar(select(func.count()).select_from(Benchmark))
            done = (select(BenchmarkCell.benchmark_id, func.count().label("done"))
                    .group_by(BenchmarkCell.benchmark_id).subquery())
            rows = session.execute(select(Benchmark.id, Benchmark.job_id, Benchmark.name, Benchmark.spec,
                                          Benchmark.status, Benchmark.total, done.c.done, Benchmark.elapsed,
                                          Benchmark.created_at, Benchmark.finished_at)
                                   .outerjoin(done, done.c.benchmark_id == Benchmark.id)
                                   .order_by(Benchmark.id.desc()).limit(limit).offset(offset)).all()
            return [BenchmarkRecord(id=r.id, job_id=r.job_id, name=r.name, spec=r.spec, status=r.status,
                                    total=r.total, done=int(r.done or 0), report=None, elapsed=r.elapsed,
                                    created_at=r.created_at, finished_at=r.finished_at) for r in rows], \
                int(total or 0)

    def cells(self, benchmark_id: int) -> list[dict[str, Any]]:
        """Every stored cell's CellResult dict, in storing order of their keys."""
        with self.db.read() as session:
            rows = session.scalars(select(BenchmarkCell.result).where(BenchmarkCell.benchmark_id == benchmark_id)
                                   .order_by(BenchmarkCell.created_at, BenchmarkCell.key))
            return [dict(r) for r in rows]

    @staticmethod
    def _row(session: Session, benchmark_id: int) -> Benchmark:
        row = session.get(Benchmark, benchmark_id)
        if row is None:
            raise NotFoundError("benchmark", benchmark_id)
        return row
