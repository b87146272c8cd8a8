"""Benchmarks: a fair benchmark's spec and report, and every finished cell (one tuning) as it completes."""

from __future__ import annotations

from datetime import datetime
from typing import Any

from sqlalchemy import JSON, BigInteger, Float, ForeignKey, Index, Integer, String
from sqlalchemy.orm import Mapped, mapped_column

from wmrlab.db.models.base import NEVER_REUSED_IDS, Base, UTCDateTime, utcnow


class Benchmark(Base):
    __tablename__ = "benchmarks"

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    job_id: Mapped[int | None] = mapped_column(ForeignKey("jobs.id", ondelete="SET NULL"))
    name: Mapped[str | None] = mapped_column(String(200))
    spec: Mapped[dict[str, Any]] = mapped_column(JSON)  # normalised BenchmarkSpec
    status: Mapped[str] = mapped_column(String(16), default="queued")  # queued, running, succeeded, cancelled
    total: Mapped[int] = mapped_column(Integer)  # cells: controllers × scenarios × optimizers × seeds
    report: Mapped[dict[str, Any] | None] = mapped_column(JSON)  # wmrlab.benchmark.benchmark_report, cells aside
    elapsed: Mapped[float | None] = mapped_column(Float)
    created_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)
    finished_at: Mapped[datetime | None] = mapped_column(UTCDateTime)

    __table_args__ = (Index("uq_benchmarks_job_id", "job_id", unique=True), NEVER_REUSED_IDS)


class BenchmarkCell(Base):
    """One finished cell: its key (controller|scenario|optimizer|seed), objective and the whole CellResult."""

    __tablename__ = "benchmark_cells"

    benchmark_id: Mapped[int] = mapped_column(ForeignKey("benchmarks.id", ondelete="CASCADE"), primary_key=True)
    key: Mapped[str] = mapped_column(String(300), primary_key=True)
    controller: Mapped[str] = mapped_column(String(64))
    scenario: Mapped[str] = mapped_column(String(100))
    optimizer: Mapped[str] = mapped_column(String(32))
    seed: Mapped[int] = mapped_column(BigInteger)
    best_objective: Mapped[float | None] = mapped_column(Float)
    result: Mapped[dict[str, Any]] = mapped_column(JSON)  # CellResult.as_dict()
    created_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)
