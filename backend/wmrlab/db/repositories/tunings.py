"""Stored tunings and their per-generation history, written by a tune job under its lease."""

from __future__ import annotations

from dataclasses import dataclass
from datetime import datetime
from typing import Any

from sqlalchemy import delete, func, select
from sqlalchemy.orm import Session

from wmrlab.db.engine import Database
from wmrlab.db.errors import NotFoundError
from wmrlab.db.models import Job, Run, Tuning, TuningGeneration, utcnow
from wmrlab.db.records import TuningRecord
from wmrlab.db.repositories.runs import finite_or_none
from wmrlab.tuning.result import GenerationReport


def generation_report(row: TuningGeneration) -> GenerationReport:
    return GenerationReport(generation=row.generation, best=row.best, mean=row.mean, worst=row.worst,
                            best_gains=row.best_gains, evaluations=row.evaluations, elapsed=row.elapsed,
                            eta=row.eta, diverged=row.diverged)


@dataclass(frozen=True)
class TuningBriefRecord:
    """A tuning as an index lists it: no history, its job's status and how many runs carry its gains."""

    id: int
    job_id: int | None
    job_status: str | None
    controller: str
    optimizer: str
    objective: str | None
    best_objective: float | None
    stopped_by: str | None
    generations: int
    runs: int
    created_at: datetime
    finished_at: datetime | None


class TuningStore:
    def __init__(self, db: Database):
        self.db = db

    def start(self, session: Session, job_id: int, controller: str, spec: dict[str, Any],
              seed: int | None, keep: int = 0) -> int:
        """The job's tuning row, created on its first attempt and reset (history cleared) on a retry; an
        attempt resuming a yielded one keeps the first `keep` generations (and their best) that one stored."""
        tuning = session.scalars(select(Tuning).where(Tuning.job_id == job_id)).one_or_none()
        if tuning is None:
            tuning = Tuning(job_id=job_id, controller=controller, spec=spec, seed=seed, created_at=utcnow())
            session.add(tuning)
            session.flush()
        else:
            session.execute(delete(TuningGeneration).where(TuningGeneration.tuning_id == tuning.id,
                                                           TuningGeneration.generation >= keep))
            if not keep:
                tuning.best_gains = tuning.best_objective = None
            tuning.stopped_by = tuning.result = None
            tuning.finished_at = None
        return tuning.id

    def add_generation(self, session: Session, tuning_id: int, report: GenerationReport) -> None:
        gains = {k: float(v) for k, v in report.best_gains.items()}
        session.merge(TuningGeneration(
            tuning_id=tuning_id, generation=int(report.generation), best=float(report.best),
            mean=float(report.mean), worst=float(report.worst), best_gains=gains,
            evaluations=int(report.evaluations), elapsed=float(report.elapsed),
            eta=finite_or_none(report.eta), diverged=None if report.diverged is None else int(report.diverged),
        ))
        tuning = session.get(Tuning, tuning_id)
        tuning.best_objective = finite_or_none(float(report.best))
        tuning.best_gains = gains

    def finish(self, session: Session, tuning_id: int, *, best_gains: dict[str, float] | None,
               best_objective: float | None, stopped_by: str, result: dict[str, Any] | None,
               seed: int | None = None) -> None:
        tuning = session.get(Tuning, tuning_id)
        if seed is not None:
            tuning.seed = seed
        if best_gains is not None:
            tuning.best_gains = {k: float(v) for k, v in best_gains.items()}
        if best_objective is not None:
            tuning.best_objective = finite_or_none(float(best_objective))
        tuning.stopped_by = stopped_by
        tuning.result = result
        tuning.finished_at = utcnow()

    def set_validation(self, session: Session, tuning_id: int, validation: dict[str, Any]) -> None:
        """Store a tuning's validation in another engine (`wmrlab.tuning.validation`) in its result."""
        tuning = session.get(Tuning, tuning_id)
        if tuning is None:
            raise NotFoundError("tuning", tuning_id)
        tuning.result = {**(tuning.result or {}), "validation": validation}

    def get(self, tuning_id: int) -> TuningRecord:
        with self.db.read() as session:
            tuning = session.get(Tuning, tuning_id)
            if tuning is None:
                raise NotFoundError("tuning", tuning_id)
            history = session.scalars(select(TuningGeneration).where(TuningGeneration.tuning_id == tuning_id)
                                      .order_by(TuningGeneration.generation)).all()
            return TuningRecord(
                id=tuning.id, job_id=tuning.job_id, controller=tuning.controller, spec=tuning.spec,
                seed=tuning.seed, best_gains=tuning.best_gains, best_objective=tuning.best_objective,
                stopped_by=tuning.stopped_by, result=tuning.result, created_at=tuning.created_at,
                finished_at=tuning.finished_at, history=[generation_report(g) for g in history],
            )

    def briefs(self, limit: int = 50, offset: int = 0) -> tuple[list[TuningBriefRecord], int]:
        """A page of tunings, newest first, and how many are stored."""
        generations = (select(func.count()).select_from(TuningGeneration)
                       .where(TuningGeneration.tuning_id == Tuning.id).scalar_subquery())
        runs = select(func.count(Run.id)).where(Run.tuning_id == Tuning.id).scalar_subquery()
        query = (select(Tuning, Job.status, generations, runs).outerjoin(Job, Job.id == Tuning.job_id)
                 .order_by(Tuning.id.desc()).limit(limit).offset(offset))
        with self.db.read() as session:
            total = int(session.scalar(select(func.count(Tuning.id))) or 0)
            rows = session.execute(query).all()
        return [TuningBriefRecord(
            id=t.id, job_id=t.job_id, job_status=status, controller=t.controller,
            optimizer=((t.spec or {}).get("optimizer") or {}).get("type", "ga"),  # the GA's spec names none
            objective=(t.spec or {}).get("objective"), best_objective=t.best_objective, stopped_by=t.stopped_by,
            generations=int(n_generations), runs=int(n_runs), created_at=t.created_at, finished_at=t.finished_at)
            for t, status, n_generations, n_runs in rows], total
