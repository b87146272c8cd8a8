"""Stored runs: written inside a job's fenced transaction, listed with filters and sorting by any metric."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
from sqlalchemy import delete, func, select
from sqlalchemy.exc import IntegrityError
from sqlalchemy.orm import Session, selectinload

from wmrlab.db import series as series_codec
from wmrlab.db.engine import Database
from wmrlab.db.series_blocks import SeriesBlocks
from wmrlab.db.errors import NotFoundError
from wmrlab.db.models import Run, RunDocument, RunSeries, RunTag, Scenario, utcnow
from wmrlab.db.records import RUN_METRICS, RUN_REALISM_METRICS, NewRun, RunRecord
from wmrlab.db.repositories.run_filter import RunFilter, filtered

SORTABLE: tuple[str, ...] = RUN_METRICS + RUN_REALISM_METRICS + (
    "id", "created_at", "name", "controller", "trajectory", "disturbance_amplitude", "duration", "job_id",
)


def finite_or_none(value: Any) -> Any:
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def run_record(run: Run, full: bool = False) -> RunRecord:
    return RunRecord(
        id=run.id, job_id=run.job_id, tuning_id=run.tuning_id, scenario_id=run.scenario_id,
        scenario_hash=run.scenario_hash, content_hash=run.content_hash, name=run.name, notes=run.notes,
        tags=run.tags, controller=run.controller, trajectory=run.trajectory, initial_pose=run.initial_pose,
        disturbance_amplitude=run.disturbance_amplitude, duration=run.duration, dt=run.dt, gains=run.gains,
        metrics=_metrics(run), diverged=run.diverged, diverged_at=run.diverged_at,
        samples=run.samples, created_at=run.created_at,
        scenario=run.document.scenario if full else None, provenance=run.document.provenance if full else None,
    )


def _metrics(run: Run) -> dict[str, Any]:
    """The thesis's metrics, and the realism ones when the run has them."""
    out = {m: getattr(run, m) for m in RUN_METRICS}
    if run.peak_current is not None:
        out.update({m: getattr(run, m) for m in RUN_REALISM_METRICS})
    return out


class RunStore:
    def __init__(self, db: Database):
        self.db = db

    # -- writing ------------------------------------------------------------------------------------------
    def add(self, session: Session, job_id: int | None, new: NewRun) -> int:
        """Insert one run (inside the caller's write transaction); returns its id."""
        scenario_id = self._scenario_id(session, new.scenario_hash, new.scenario_body)
        metrics = {m: finite_or_none(new.metrics.get(m)) for m in RUN_METRICS + RUN_REALISM_METRICS}
        run = Run(
            job_id=job_id, job_slot=new.slot if job_id is not None else None, scenario_id=scenario_id,
            tuning_id=new.tuning_id, content_hash=new.content_hash, scenario_hash=new.scenario_hash,
            name=new.name, notes=new.notes, controller=new.controller,
            trajectory=new.scenario["trajectory"]["type"], initial_pose=list(new.scenario["initial_pose"]),
            disturbance_amplitude=new.scenario["disturbance"]["amplitude"], duration=new.scenario["duration"],
            dt=new.scenario["dt"], gains=new.gains,
            document=RunDocument(scenario=new.scenario, provenance=new.provenance),
            diverged=bool(new.metrics.get("diverged", False)),
            diverged_at=finite_or_none(new.metrics.get("diverged_at")),
            samples=int(new.metrics.get("samples", 0)), created_at=utcnow(), **metrics,
        )
        run.tag_rows = [RunTag(tag=t, position=i) for i, t in enumerate(dict.fromkeys(new.tags))]
        session.add(run)
        session.flush()
        if new.series is not None:
            samples, channels = new.series_shape
            session.add(RunSeries(run_id=run.id, channels=list(new.series_channels), samples=samples,
                                  encoding=new.series_encoding, data=new.series))
        return run.id

    @staticmethod
    def _scenario_id(session: Session, scenario_hash: str, body: dict[str, Any]) -> int:
        found = session.scalar(select(Scenario.id).where(Scenario.hash == scenario_hash))
        if found is not None:
            return found
        try:
            with session.begin_nested():
                row = Scenario(hash=scenario_hash, trajectory=body["trajectory"]["type"], body=body,
                               created_at=utcnow())
                session.add(row)
            return row.id
        except IntegrityError:  # inserted concurrently (PostgreSQL; SQLite serialises writers)
            return session.scalar(select(Scenario.id).where(Scenario.hash == scenario_hash))

    def stored_with_hash(self, session: Session, content_hash: str) -> int | None:
        """The newest run with this dedupe hash as the caller's write transaction sees it, the hash locked until
        that transaction ends: two jobs storing the same scenario at once store it once. SQLite's write lock
        serialises the writers already; on PostgreSQL a transaction-scoped advisory lock on the hash does."""
        if session.get_bind().dialect.name == "postgresql":
            session.execute(select(func.pg_advisory_xact_lock(func.hashtextextended(content_hash, 0))))
        return self.find_by_hash(content_hash, session)

    @staticmethod
    def link_tuning(session: Session, run_id: int, tuning_id: int | None) -> None:
        """Label a stored run with the tuning whose gains it ran, when it has none: a run reused for a request
        naming a tuning is then read as that tuning's, not as custom gains (a link it has already stays)."""
        if tuning_id is None:
            return
        run = session.get(Run, run_id)
        if run is not None and run.tuning_id is None:
            run.tuning_id = tuning_id

    def label_with_tuning(self, run_ids: Sequence[int], tuning_id: int | None) -> None:
        """`link_tuning` for each of the stored runs, in a write transaction of its own."""
        if tuning_id is None:
            return
        with self.db.write() as session:
            for run_id in run_ids:
                self.link_tuning(session, run_id, tuning_id)

    @staticmethod
    def in_slot(session: Session, job_id: int, slot: int) -> int | None:
        """The run job `job_id` stored in `slot`, if it stored one."""
        return session.scalar(select(Run.id).where(Run.job_id == job_id, Run.job_slot == slot))

    def find_by_hash(self, content_hash: str, session: Session | None = None) -> int | None:
        """The newest run with this dedupe hash, if any."""
        query = select(Run.id).where(Run.content_hash == content_hash).order_by(Run.id.desc()).limit(1)
        if session is not None:
            return session.scalar(query)
        with self.db.read() as own:
            return own.scalar(query)

    def update(self, run_id: int, *, name: str | None = None, notes: str | None = None,
               tags: list[str] | None = None, fields: set[str] = frozenset()) -> RunRecord:
        """Set the fields named in `fields` (so that None can clear name or notes)."""
        with self.db.write() as session:
            run = session.get(Run, run_id)
            if run is None:
                raise NotFoundError("run", run_id)
            if "name" in fields:
                run.name = name
            if "notes" in fields:
                run.notes = notes
            if "tags" in fields:
                run.tag_rows.clear()
                session.flush()
                run.tag_rows.extend(RunTag(tag=t, position=i) for i, t in enumerate(dict.fromkeys(tags or [])))
            session.flush()
            return run_record(run, full=True)

    def delete(self, run_id: int) -> None:
        with self.db.write() as session:
            run = session.get(Run, run_id)
            if run is None:
                raise NotFoundError("run", run_id)
            session.execute(delete(RunSeries).where(RunSeries.run_id == run_id))
            session.execute(delete(RunDocument).where(RunDocument.run_id == run_id))
            session.delete(run)

    # -- reading ------------------------------------------------------------------------------------------
    def get(self, run_id: int) -> RunRecord:
        with self.db.read() as session:
            run = session.get(Run, run_id)
            if run is None:
                raise NotFoundError("run", run_id)
            return run_record(run, full=True)

    def get_many(self, run_ids: Sequence[int], full: bool = False) -> list[RunRecord]:
        """The runs in the order asked; NotFoundError names the first missing id."""
        with self.db.read() as session:
            query = select(Run).where(Run.id.in_(list(run_ids)))
            if full:
                query = query.options(selectinload(Run.document))
            rows = {r.id: r for r in session.scalars(query)}
            for run_id in run_ids:
                if run_id not in rows:
                    raise NotFoundError("run", run_id)
            return [run_record(rows[i], full=full) for i in run_ids]

    def list(self, where: RunFilter = RunFilter(), *, sort: str = "-id", limit: int = 50,
             offset: int = 0, full: bool = False) -> tuple[list[RunRecord], int]:
        """A page of runs and the total matching; `sort` is a SORTABLE column, "-" first for descending;
        `full` reads each run's scenario and provenance too."""
        descending = sort.startswith("-")
        column_name = sort.lstrip("-+")
        if column_name not in SORTABLE:
            raise ValueError(f"sort: unknown column {column_name!r}")
        column = getattr(Run, column_name)
        order = column.desc() if descending else column.asc()
        # NULLs (non-finite metrics) last either way, then id for a stable order. The page's ids are sorted
        # first and its rows fetched after: sorting whole rows of a large table costs far more than the ids.
        page = (filtered(select(Run.id), where)
                .order_by(column.is_(None), order, Run.id.desc() if descending else Run.id.asc())
                .limit(limit).offset(offset))
        with self.db.read() as session:
            total = session.scalar(filtered(select(func.count(Run.id)), where))
            ids = session.scalars(page).all()
            query = select(Run).where(Run.id.in_(ids))
            if full:
                query = query.options(selectinload(Run.document))
            rows = {r.id: r for r in session.scalars(query)} if ids else {}
            return [run_record(rows[i], full=full) for i in ids], int(total or 0)

    def series_blocks(self, run_id: int) -> SeriesBlocks:
        """A run's stored series read a block of one channel at a time (downloads that stream): only its
        channel names and length are read now."""
        with self.db.read() as session:
            row = session.execute(select(RunSeries.channels, RunSeries.samples, RunSeries.encoding)
                                  .where(RunSeries.run_id == run_id)).one_or_none()
            if row is None:
                if session.get(Run, run_id) is None:
                    raise NotFoundError("run", run_id)
                raise NotFoundError("time series of run", run_id)

        def read(ranges):
            return self.db.read_ranges(RunSeries.data, RunSeries.run_id, run_id, ranges)

        return SeriesBlocks(read, row.channels, row.samples, row.encoding)

    def series(self, run_id: int) -> tuple[list[str], np.ndarray]:
        """(channel names, (samples, channels) array) of a run."""
        with self.db.read() as session:
            row = session.get(RunSeries, run_id)
            if row is None:
                if session.get(Run, run_id) is None:
                    raise NotFoundError("run", run_id)
                raise NotFoundError("time series of run", run_id)
            data = series_codec.unpack(row.data, row.samples, len(row.channels), row.encoding)
            return list(row.channels), data
