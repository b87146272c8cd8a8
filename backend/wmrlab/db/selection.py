"""Reading what the exports and figures draw from, through the repositories: a selection's run records (with
their series), a tuning's record, a campaign's record and result rows. The reports compute from what is read
here and never open the database themselves."""

from __future__ import annotations

import re
from collections.abc import Callable, Iterator

from sqlalchemy import select

from wmrlab.campaigns.result_arrays import ResultArrays
from wmrlab.db.engine import Database
from wmrlab.db.errors import NotFoundError
from wmrlab.db.job_states import JobKind
from wmrlab.db.models import Scenario, Tuning
from wmrlab.db.repositories import JobStore, RunFilter, RunStore, TuningStore
from wmrlab.db.repositories.campaigns import CampaignStore
from wmrlab.db.series_blocks import SeriesBlocks
from wmrlab.errors import SpecError
from wmrlab.records.campaigns import CampaignRecord
from wmrlab.records.runs import RunRecord, StoredRun
from wmrlab.records.selection import MAX_RUNS, EmptySelection, RunSelection, SelectionError
from wmrlab.records.tunings import TuningRecord

_HEX = re.compile(r"[0-9a-f]{6,64}")


def resolve_scenario_hash(db: Database, prefix: str) -> str:
    """The full scenario hash that `prefix` starts; an error when none or several do."""
    text = prefix.strip().lower()
    if not _HEX.fullmatch(text):
        raise SpecError("scenario", prefix, "allowed: a scenario hash, or its first 6 or more hex digits")
    with db.read() as session:
        found = session.scalars(select(Scenario.hash).where(Scenario.hash.startswith(text, autoescape=True))
                                .order_by(Scenario.hash).limit(5)).all()
    if not found:
        raise EmptySelection("scenario", prefix, "no stored scenario has this hash")
    if len(found) > 1:
        raise SpecError("scenario", prefix, f"ambiguous; it starts {', '.join(h[:12] for h in found)}…")
    return found[0]


def select_records(db: Database, selection: RunSelection) -> list[RunRecord]:
    """Full run records of the selection, in the order of `runs` when ids are given, else in the job's order
    (its controllers as submitted, runs it reused from earlier jobs included), else by id."""
    if selection.empty:
        raise SelectionError("selection", None, "name runs by id (--runs), --job, --tag or --scenario")
    store = RunStore(db)
    order: list[int] | None = None
    if selection.runs:
        if len(selection.runs) > MAX_RUNS:
            raise SpecError("runs", len(selection.runs), f"at most {MAX_RUNS} runs in one export")
        store.get_many(selection.runs)  # NotFoundError names the first unknown id
        order = list(selection.runs)
    if selection.job is not None:
        job_runs = _job_run_ids(db, store, selection.job)
        order = [i for i in order if i in set(job_runs)] if order is not None else job_runs
    scenario = resolve_scenario_hash(db, selection.scenario) if selection.scenario is not None else None
    where = RunFilter(tag=selection.tag, scenario_hash=scenario, ids=order)
    page, total = store.list(where, sort="id", limit=MAX_RUNS + 1)
    if total == 0:
        raise EmptySelection("selection", selection.describe(), "no stored run matches")
    if total > MAX_RUNS:
        raise SpecError("selection", selection.describe(),
                        f"{total} runs match; at most {MAX_RUNS} in one export")
    ids = [r.id for r in page]
    if order is not None:
        chosen = set(ids)
        ids = [i for i in order if i in chosen]
    return store.get_many(ids, full=True)


def _job_run_ids(db: Database, store: RunStore, job_id: int) -> list[int]:
    job = JobStore(db).get(job_id)  # NotFoundError for an unknown job
    ids = list(dict.fromkeys(job.run_ids))
    if not ids:
        page, _ = store.list(RunFilter(job_id=job_id), sort="id", limit=MAX_RUNS + 1)
        ids = [r.id for r in page]
    if not ids:
        raise EmptySelection("job", job_id, f"the job is {job.status} and has no stored runs")
    return ids


def stored_runs(db: Database, selection: RunSelection) -> Iterator[StoredRun]:
    """The selection's runs with their series, in its order, read one at a time as they are taken (so that a
    thousand long runs are never all in memory)."""
    store = RunStore(db)
    for record in select_records(db, selection):
        channels, values = store.series(record.id)
        yield StoredRun(record, tuple(channels), values)


def stored_run(db: Database, run_id: int) -> StoredRun:
    """One run's full record and full-resolution series."""
    store = RunStore(db)
    record = store.get(run_id)
    channels, values = store.series(run_id)
    return StoredRun(record, tuple(channels), values)


def figure_records(db: Database, selection: RunSelection, tuning: int | None = None
                   ) -> tuple[Iterator[StoredRun], TuningRecord | None]:
    """What a figure export draws: the tuning's record when a tuning is named, else the selection's runs."""
    if tuning is not None:
        return iter(()), tuning_for(db, tuning=tuning)
    return stored_runs(db, selection), None


def run_blocks(db: Database, run_id: int) -> tuple[RunRecord, SeriesBlocks]:
    """A run's record and its stored series, to be read a block of samples at a time."""
    store = RunStore(db)
    return store.get(run_id), store.series_blocks(run_id)


def tuning_for(db: Database, *, tuning: int | None = None, job: int | None = None) -> TuningRecord:
    """A tuning by its id, or the tuning a `tune` job produced."""
    store = TuningStore(db)
    if tuning is not None:
        return store.get(tuning)
    if job is None:
        raise SelectionError("tuning", None, "name a tuning with --tuning ID or its job with --job ID")
    record = JobStore(db).get(job)
    tuning_id = record.tuning_id
    if tuning_id is None:
        with db.read() as session:
            tuning_id = session.scalar(select(Tuning.id).where(Tuning.job_id == job))
    if tuning_id is None:
        raise NotFoundError("tuning of job", job)
    return store.get(tuning_id)


def gain_records(db: Database, selection: RunSelection, tuning: int | None = None
                 ) -> tuple[TuningRecord | None, list[RunRecord]]:
    """What a gains export shows: a tuning's record — by `tuning`, or by the selection's job when that job is
    a tuning — else the selected runs' records."""
    if tuning is not None or (selection.job is not None and not selection.runs
                              and JobStore(db).get(selection.job).kind == JobKind.TUNE):
        return tuning_for(db, tuning=tuning, job=selection.job if tuning is None else None), []
    return None, select_records(db, selection)


def campaign_arrays(store: CampaignStore, record: CampaignRecord) -> ResultArrays:
    """A stored campaign's result rows (its samples and their metrics)."""
    return ResultArrays.from_records(record.layout, store.samples(record.id), store.metrics(record.id))


def campaign_records(db: Database, campaign_id: int) -> tuple[CampaignRecord, Callable[[], ResultArrays]]:
    """A campaign's record and the reader of its result rows, which its exports call only when they need
    them (`reports.campaign_exports.needs_rows`)."""
    store = CampaignStore(db)
    record = store.get(campaign_id)
    return record, lambda: campaign_arrays(store, record)
