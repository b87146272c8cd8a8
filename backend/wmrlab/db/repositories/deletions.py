"""Deleting stored results, each in one transaction, and saying beforehand exactly what goes and what stays.

Every `plan_*` answers a `DeletionPlan` (counted inside the transaction that would delete) and every
`delete_*` deletes what its plan lists and returns that plan. What each removes and keeps:

- runs: the runs with their time series, scenario documents and tags; their jobs and tunings stay (a job's
  page then lists only its runs still stored).
- a job (not while queued or running): the job, its events, and the tuning, campaign or benchmark it
  produced; its runs are kept (no longer linked to it) unless `with_runs`.
- a tuning: the tuning and its generations; the job that ran it stays, and so do the campaigns that used it;
  the runs of its tuned gains are kept (no longer linked to it) unless `with_runs`.
- a campaign (not while its job is queued or running): the campaign, its samples and metric rows, and its job
  with its events; its runs (its worst samples', and those opened from its samples: tagged `campaign-<id>`)
  are kept unless `with_runs`; a robust tuning made for it stays.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

from sqlalchemy import delete, func, select, update
from sqlalchemy.orm import Session

from wmrlab.db.engine import Database
from wmrlab.db.errors import ConflictError, NotFoundError
from wmrlab.db.job_states import FINISHED
from wmrlab.db.models import (Benchmark, BenchmarkCell, Campaign, CampaignMetrics, CampaignSample, Job, JobEvent,
                              Run, RunDocument, RunSeries, RunTag, Tuning, TuningGeneration)

MAX_BULK_RUNS = 1000


@dataclass(frozen=True)
class Part:
    """`count` rows of one kind and, for the kinds a page links to, their ids."""

    what: str  # plural: "runs", "time series", "job events"
    count: int
    ids: tuple[int, ...] = ()

    def counted(self) -> str:
        """The count and its kind: "1 run", "3 runs", "2 time series"."""
        one = self.count == 1 and self.what.endswith("s") and not self.what.endswith("series")
        return f"{self.count} {self.what[:-1] if one else self.what}"


@dataclass(frozen=True)
class DeletionPlan:
    target: str  # "job 4", "runs 3, 5"
    removes: tuple[Part, ...]
    keeps: tuple[Part, ...] = ()
    notes: tuple[str, ...] = field(default=())

    @property
    def run_ids(self) -> list[int]:
        """The runs it names, removed or kept."""
        return [i for p in self.removes + self.keeps if p.what == "runs" for i in p.ids]

    def summary(self) -> str:
        """One sentence for a confirmation: "Deletes job 4: 1 job, 9 job events. Keeps 3 runs (…)."."""
        removes = ", ".join(p.counted() for p in self.removes if p.count) or "nothing else"
        text = f"Deletes {self.target}: {removes}."
        kept = [p.counted() for p in self.keeps if p.count]
        if kept:
            text += f" Keeps {', '.join(kept)}."
        return " ".join([text, *self.notes])


def _ids(session: Session, query) -> tuple[int, ...]:
    return tuple(session.scalars(query).all())


def _count(session: Session, model, *where) -> int:
    return int(session.scalar(select(func.count()).select_from(model).where(*where)) or 0)


def _run_parts(session: Session, run_ids: Sequence[int]) -> list[Part]:
    ids = list(run_ids)
    return [Part("runs", len(ids), tuple(ids)),
            Part("time series", _count(session, RunSeries, RunSeries.run_id.in_(ids)))]


def _delete_runs(session: Session, run_ids: Sequence[int]) -> None:
    ids = list(run_ids)
    for model in (RunSeries, RunDocument, RunTag):
        session.execute(delete(model).where(model.run_id.in_(ids)))
    session.execute(delete(Run).where(Run.id.in_(ids)))


def _plan(session: Session, target: str, removes: list[Part], keeps: tuple[Part, ...], runs: tuple[int, ...],
          with_runs: bool, kept_note: str) -> DeletionPlan:
    """`removes` and `keeps`, with `runs` on the side `with_runs` puts them."""
    if with_runs:
        return DeletionPlan(target, tuple(removes + _run_parts(session, runs)), keeps)
    return DeletionPlan(target, tuple(removes), keeps + (Part("runs", len(runs), runs),),
                        notes=(kept_note,) if runs else ())


def _stored(session: Session, model, what: str, ident: int):
    row = session.get(model, ident)
    if row is None:
        raise NotFoundError(what, ident)
    return row


def _finished_job(session: Session, job_id: int, what: str) -> Job | None:
    job = session.get(Job, job_id)
    if job is not None and job.status not in FINISHED:
        raise ConflictError(f"{what} is {job.status}; cancel job {job_id} first, then delete it")
    return job


class DeletionStore:
    def __init__(self, db: Database):
        self.db = db

    # -- runs ---------------------------------------------------------------------------------------------
    def plan_runs(self, run_ids: Sequence[int]) -> DeletionPlan:
        with self.db.read() as session:
            return self._plan_runs(session, run_ids)

    def delete_runs(self, run_ids: Sequence[int]) -> DeletionPlan:
        with self.db.write() as session:
            plan = self._plan_runs(session, run_ids)
            _delete_runs(session, run_ids)
            return plan

    @staticmethod
    def _plan_runs(session: Session, run_ids: Sequence[int]) -> DeletionPlan:
        stored = set(_ids(session, select(Run.id).where(Run.id.in_(list(run_ids)))))
        missing = [i for i in run_ids if i not in stored]
        if missing:
            raise NotFoundError("run", missing[0], field="ids")
        named = Run.id.in_(list(run_ids))
        jobs = _ids(session, select(Run.job_id).where(named, Run.job_id.is_not(None)).distinct())
        tunings = _ids(session, select(Run.tuning_id).where(named, Run.tuning_id.is_not(None)).distinct())
        return DeletionPlan(target=f"run{'s' if len(run_ids) > 1 else ''} {', '.join(map(str, run_ids))}",
                            removes=tuple(_run_parts(session, run_ids)),
                            keeps=(Part("jobs", len(jobs), jobs), Part("tunings", len(tunings), tunings)),
                            notes=("Compare links naming these runs will say they are gone.",))

    # -- a job --------------------------------------------------------------------------------------------
    def plan_job(self, job_id: int, with_runs: bool = False) -> DeletionPlan:
        with self.db.read() as session:
            return self._plan_job(session, job_id, with_runs)

    def delete_job(self, job_id: int, with_runs: bool = False) -> DeletionPlan:
        with self.db.write() as session:
            plan = self._plan_job(session, job_id, with_runs)
            self._delete_job(session, job_id, plan, with_runs)
            return plan

    def _plan_job(self, session: Session, job_id: int, with_runs: bool) -> DeletionPlan:
        _stored(session, Job, "job", job_id)
        _finished_job(session, job_id, f"job {job_id}")
        tunings = _ids(session, select(Tuning.id).where(Tuning.job_id == job_id))
        campaigns = _ids(session, select(Campaign.id).where(Campaign.job_id == job_id))
        benchmarks = _ids(session, select(Benchmark.id).where(Benchmark.job_id == job_id))
        runs = _ids(session, select(Run.id).where((Run.job_id == job_id) | Run.tuning_id.in_(tunings)))
        removes = [
            Part("jobs", 1, (job_id,)), Part("job events", _count(session, JobEvent, JobEvent.job_id == job_id)),
            Part("tunings", len(tunings), tunings),
            Part("tuning generations", _count(session, TuningGeneration, TuningGeneration.tuning_id.in_(tunings))),
            Part("campaigns", len(campaigns), campaigns),
            Part("campaign samples", _count(session, CampaignSample, CampaignSample.campaign_id.in_(campaigns))),
            Part("benchmarks", len(benchmarks), benchmarks),
            Part("benchmark cells", _count(session, BenchmarkCell, BenchmarkCell.benchmark_id.in_(benchmarks)))]
        return _plan(session, f"job {job_id}", removes, (), runs, with_runs,
                     "The runs kept stay in the runs table, no longer linked to the job.")

    @staticmethod
    def _delete_job(session: Session, job_id: int, plan: DeletionPlan, with_runs: bool) -> None:
        parts = {p.what: p.ids for p in plan.removes}
        runs = plan.run_ids
        if with_runs:
            _delete_runs(session, runs)
        else:
            session.execute(update(Run).where(Run.id.in_(runs)).values(job_id=None, job_slot=None))
            session.execute(update(Run).where(Run.tuning_id.in_(parts["tunings"])).values(tuning_id=None))
        session.execute(update(Campaign).where(Campaign.tuning_id.in_(parts["tunings"])).values(tuning_id=None))
        tunings, campaigns, benchmarks = parts["tunings"], parts["campaigns"], parts["benchmarks"]
        for model, key, ids in ((TuningGeneration, "tuning_id", tunings), (Tuning, "id", tunings),
                                (CampaignMetrics, "campaign_id", campaigns), (CampaignSample, "campaign_id", campaigns),
                                (Campaign, "id", campaigns), (BenchmarkCell, "benchmark_id", benchmarks),
                                (Benchmark, "id", benchmarks), (JobEvent, "job_id", (job_id,)), (Job, "id", (job_id,))):
            session.execute(delete(model).where(getattr(model, key).in_(list(ids))))

    # -- a tuning -----------------------------------------------------------------------------------------
    def plan_tuning(self, tuning_id: int, with_runs: bool = False) -> DeletionPlan:
        with self.db.read() as session:
            return self._plan_tuning(session, tuning_id, with_runs)

    def delete_tuning(self, tuning_id: int, with_runs: bool = False) -> DeletionPlan:
        with self.db.write() as session:
            plan = self._plan_tuning(session, tuning_id, with_runs)
            runs = plan.run_ids
            if with_runs:
                _delete_runs(session, runs)
            else:
                session.execute(update(Run).where(Run.id.in_(runs)).values(tuning_id=None))
            session.execute(update(Campaign).where(Campaign.tuning_id == tuning_id).values(tuning_id=None))
            session.execute(delete(TuningGeneration).where(TuningGeneration.tuning_id == tuning_id))
            session.execute(delete(Tuning).where(Tuning.id == tuning_id))
            return plan

    @staticmethod
    def _plan_tuning(session: Session, tuning_id: int, with_runs: bool) -> DeletionPlan:
        tuning = _stored(session, Tuning, "tuning", tuning_id)
        if tuning.job_id is not None:
            _finished_job(session, tuning.job_id, f"tuning {tuning_id}")
        runs = _ids(session, select(Run.id).where(Run.tuning_id == tuning_id))
        generations = _count(session, TuningGeneration, TuningGeneration.tuning_id == tuning_id)
        removes = [Part("tunings", 1, (tuning_id,)), Part("tuning generations", generations)]
        job = (Part("jobs", 1, (tuning.job_id,)),) if tuning.job_id is not None else ()
        campaigns = _ids(session, select(Campaign.id).where(Campaign.tuning_id == tuning_id))
        keeps = job + (Part("campaigns", len(campaigns), campaigns),)
        return _plan(session, f"tuning {tuning_id}", removes, keeps, runs, with_runs,
                     "The runs of its tuned gains are kept, no longer linked to it.")

    # -- a campaign ---------------------------------------------------------------------------------------
    def plan_campaign(self, campaign_id: int, with_runs: bool = False) -> DeletionPlan:
        with self.db.read() as session:
            return self._plan_campaign(session, campaign_id, with_runs)

    def delete_campaign(self, campaign_id: int, with_runs: bool = False) -> DeletionPlan:
        with self.db.write() as session:
            plan = self._plan_campaign(session, campaign_id, with_runs)
            runs = [i for p in plan.removes if p.what == "runs" for i in p.ids]
            _delete_runs(session, runs)
            for model in (CampaignMetrics, CampaignSample):
                session.execute(delete(model).where(model.campaign_id == campaign_id))
            job = session.scalar(select(Campaign.job_id).where(Campaign.id == campaign_id))
            session.execute(delete(Campaign).where(Campaign.id == campaign_id))
            if job is not None:
                session.execute(update(Tuning).where(Tuning.job_id == job).values(job_id=None))
                session.execute(update(Run).where(Run.job_id == job).values(job_id=None, job_slot=None))
                session.execute(delete(JobEvent).where(JobEvent.job_id == job))
                session.execute(delete(Job).where(Job.id == job))
            return plan

    @staticmethod
    def _plan_campaign(session: Session, campaign_id: int, with_runs: bool) -> DeletionPlan:
        campaign = _stored(session, Campaign, "campaign", campaign_id)
        job = _finished_job(session, campaign.job_id, f"campaign {campaign_id}") if campaign.job_id else None
        samples = _count(session, CampaignSample, CampaignSample.campaign_id == campaign_id)
        removes = [Part("campaigns", 1, (campaign_id,)), Part("campaign samples", samples)]
        if job is not None:
            events = _count(session, JobEvent, JobEvent.job_id == job.id)
            removes += [Part("jobs", 1, (job.id,)), Part("job events", events)]
        tagged = select(RunTag.run_id).where(RunTag.tag == f"campaign-{campaign_id}")
        linked = Run.id.in_(tagged)
        if campaign.job_id is not None:
            linked = linked | (Run.job_id == campaign.job_id)
        runs = _ids(session, select(Run.id).where(linked))
        tunings = _ids(session, select(Tuning.id).where(Tuning.id == campaign.tuning_id))
        keeps = (Part("tunings", len(tunings), tunings),)
        return _plan(session, f"campaign {campaign_id}", removes, keeps, runs, with_runs,
                     f"Its runs stay in the runs table (tagged campaign-{campaign_id}).")
