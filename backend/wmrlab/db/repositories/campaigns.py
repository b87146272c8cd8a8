"""Stored campaigns: created with their job, written by the campaign task under its lease, read back as records."""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import Any

from sqlalchemy import delete, func, insert, select
from sqlalchemy.orm import Session

from wmrlab.db.engine import Database
from wmrlab.db.errors import NotFoundError
from wmrlab.db.job_states import JobStatus
from wmrlab.db.models import Campaign, CampaignMetrics, CampaignSample, Job, utcnow
from wmrlab.db.records import RUN_METRICS, RUN_REALISM_METRICS
from wmrlab.records.campaigns import CampaignRecord
from wmrlab.db.repositories.runs import finite_or_none


def _record(row: Campaign) -> CampaignRecord:
    return CampaignRecord(
        id=row.id, job_id=row.job_id, name=row.name, spec=row.spec, content_hash=row.content_hash, seed=row.seed,
        status=JobStatus(row.status), total=row.total, done=row.done, layout=row.layout, summary=row.summary,
        tuning_id=row.tuning_id, elapsed=row.elapsed, created_at=row.created_at, finished_at=row.finished_at,
    )


def metrics_row(values: Mapping[str, Any]) -> dict[str, Any]:
    """The metric columns of one result (a `Metrics.as_dict()`, the realism ones NULL when it has none),
    non-finite values as NULL."""
    row = {m: finite_or_none(values.get(m)) for m in RUN_METRICS + RUN_REALISM_METRICS}
    row["diverged"] = bool(values.get("diverged", False))
    row["diverged_at"] = finite_or_none(values.get("diverged_at"))
    row["samples"] = int(values.get("samples", 0))
    return row


class CampaignStore:
    def __init__(self, db: Database):
        self.db = db

    # -- writing ------------------------------------------------------------------------------------------
    def create(self, session: Session, *, job_id: int, name: str | None, spec: dict[str, Any], content_hash: str,
               seed: int | None, total: int) -> int:
        """The job's campaign row, created once (a second call for the same job returns the same id)."""
        row = session.scalars(select(Campaign).where(Campaign.job_id == job_id)).one_or_none()
        if row is None:
            row = Campaign(job_id=job_id, name=name, spec=spec, content_hash=content_hash, seed=seed,
                           status=JobStatus.QUEUED, total=total, done=0, created_at=utcnow())
            session.add(row)
            session.flush()
        return row.id

    def start(self, session: Session, campaign_id: int, layout: dict[str, Any], total: int) -> None:
        """Running from scratch: the rows of an earlier attempt are removed."""
        session.execute(delete(CampaignMetrics).where(CampaignMetrics.campaign_id == campaign_id))
        session.execute(delete(CampaignSample).where(CampaignSample.campaign_id == campaign_id))
        row = self._row(session, campaign_id)
        row.status, row.layout, row.total, row.done = JobStatus.RUNNING, layout, total, 0
        row.summary = row.elapsed = row.finished_at = None

    def progress(self, session: Session, campaign_id: int, done: int) -> None:
        self._row(session, campaign_id).done = done

    def set_tuning(self, session: Session, campaign_id: int, tuning_id: int, spec: dict[str, Any],
                   layout: dict[str, Any], total: int) -> None:
        """After a robust tuning: the campaign now includes the tuned controller."""
        row = self._row(session, campaign_id)
        row.tuning_id, row.spec, row.layout, row.total = tuning_id, spec, layout, total

    def finish(self, session: Session, campaign_id: int, *, status: JobStatus, done: int, elapsed: float,
               summary: dict[str, Any] | None = None, samples: Iterable[dict[str, Any]] = (),
               metrics: Iterable[dict[str, Any]] = ()) -> None:
        """The final state; `samples` ({sample, parameters, grid_index, draw}) and `metrics` ({sample, slot,
        metrics}) are inserted in bulk."""
        sample_rows = [{"campaign_id": campaign_id, **s} for s in samples]
        metric_rows = [{"campaign_id": campaign_id, "sample": m["sample"], "slot": m["slot"],
                        **metrics_row(m["metrics"])} for m in metrics]
        if sample_rows:
            session.execute(insert(CampaignSample), sample_rows)
        if metric_rows:
            session.execute(insert(CampaignMetrics), metric_rows)
        row = self._row(session, campaign_id)
        row.status, row.done, row.elapsed, row.summary = status, done, elapsed, summary
        row.finished_at = utcnow()

    @staticmethod
    def _row(session: Session, campaign_id: int) -> Campaign:
        row = session.get(Campaign, campaign_id)
        if row is None:
            raise NotFoundError("campaign", campaign_id)
        return row

    # -- reading ------------------------------------------------------------------------------------------
    def get(self, campaign_id: int) -> CampaignRecord:
        with self.db.read() as session:
            return _record(self._row(session, campaign_id))

    def by_job(self, job_id: int) -> CampaignRecord | None:
        with self.db.read() as session:
            row = session.scalars(select(Campaign).where(Campaign.job_id == job_id)).one_or_none()
            return None if row is None else _record(row)

    def list(self, limit: int = 50, offset: int = 0) -> tuple[list[CampaignRecord], int]:
        with self.db.read() as session:
            total = session.scalar(select(func.count()).select_from(Campaign))
            rows = session.scalars(select(Campaign).order_by(Campaign.id.desc()).limit(limit).offset(offset)).all()
            return [_record(r) for r in rows], int(total or 0)

    def samples(self, campaign_id: int, limit: int | None = None, offset: int = 0) -> list[dict[str, Any]]:
        """{sample, parameters, grid_index, draw} in sample order."""
        with self.db.read() as session:
            self._row(session, campaign_id)
            query = select(CampaignSample).where(CampaignSample.campaign_id == campaign_id) \
                .order_by(CampaignSample.sample).offset(offset)
            if limit is not None:
                query = query.limit(limit)
            return [{"sample": s.sample, "parameters": s.parameters, "grid_index": s.grid_index, "draw": s.draw}
                    for s in session.scalars(query)]

    def metrics(self, campaign_id: int, samples: tuple[int, int] | None = None) -> list[dict[str, Any]]:
        """{sample, slot, metrics} in (sample, slot) order; `samples` = [first, stop) limits the samples."""
        with self.db.read() as session:
            query = select(CampaignMetrics).where(CampaignMetrics.campaign_id == campaign_id)
            if samples is not None:
                query = query.where(CampaignMetrics.sample >= samples[0], CampaignMetrics.sample < samples[1])
            query = query.order_by(CampaignMetrics.sample, CampaignMetrics.slot)
            out = []
            for m in session.scalars(query):
                values = {name: getattr(m, name) for name in RUN_METRICS}
                if m.peak_current is not None:  # a sample with the realism layers
                    values.update({name: getattr(m, name) for name in RUN_REALISM_METRICS})
                values.update(diverged=m.diverged, diverged_at=m.diverged_at, samples=m.samples)
                out.append({"sample": m.sample, "slot": m.slot, "metrics": values})
            return out

    def sample_rows(self, record: CampaignRecord, limit: int | None = None,
                    offset: int = 0) -> list[dict[str, Any]]:
        """{sample, parameters, grid_index, draw, metrics}: each sample with its metrics per controller slot
        (None for a slot without a stored row)."""
        samples = self.samples(record.id, limit=limit, offset=offset)
        if not samples:
            return []
        slots = len((record.layout or {}).get("labels") or [])
        by_sample: dict[int, list] = {s["sample"]: [None] * slots for s in samples}
        for m in self.metrics(record.id, (samples[0]["sample"], samples[-1]["sample"] + 1)):
            if m["sample"] in by_sample:
                by_sample[m["sample"]][m["slot"]] = m["metrics"]
        return [{**s, "metrics": by_sample[s["sample"]]} for s in samples]

    def state(self, record: CampaignRecord) -> tuple[JobStatus, str | None]:
        """(status, error): its job's, which is the record of the state; the row's own without a job."""
        if record.job_id is None:
            return record.status, None
        with self.db.read() as session:
            job = session.get(Job, record.job_id)
            if job is None:
                return record.status, None
            return JobStatus(job.status), job.error

    def count_samples(self, campaign_id: int) -> int:
        with self.db.read() as session:
            return int(session.scalar(select(func.count()).select_from(CampaignSample)
                                      .where(CampaignSample.campaign_id == campaign_id)) or 0)
