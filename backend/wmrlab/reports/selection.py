"""Reading what the exports need from the database, through the storage layer's repositories.

A selection names runs by id, by job, by tag and/or by scenario hash (a unique prefix of at least six hex
digits is enough, as with git); every criterion given must hold (they are combined with AND). Ids that do
not exist and selections that match nothing are errors that say so — an export never silently prints an
empty table.
"""

from __future__ import annotations

import re
from collections.abc import Iterator, Sequence
from dataclasses import dataclass

from sqlalchemy import select

from wmrlab.db.engine import Database
from wmrlab.db.errors import NotFoundError
from wmrlab.db.job_states import JobKind
from wmrlab.db.models import Scenario, Tuning
from wmrlab.db.records import RunRecord, TuningRecord
from wmrlab.db.repositories import JobStore, RunFilter, RunStore, TuningStore
from wmrlab.db.repositories.campaigns import CampaignRecord, CampaignStore
from wmrlab.db.series_blocks import SeriesBlocks
from wmrlab.campaigns.result_arrays import ResultArrays
from wmrlab.errors import SpecError
from wmrlab.reports.comparison import run_labels
from wmrlab.reports.compared_run import ComparedRun
from wmrlab.reports.gains import GainSet
from wmrlab.reports.timeseries import RunSeries

MAX_RUNS = 1000  # rows of one export
MAX_ID = 2**62
_HEX = re.compile(r"[0-9a-f]{6,64}")


class SelectionError(SpecError):
    """A selection that names nothing or matches nothing; without a value the message is just what to do."""

    def __init__(self, field: str, value: object, allowed: str):
        super().__init__(field, value, allowed)
        if value is None:
            self.args = (f"{field}: {allowed}",)


class EmptySelection(SelectionError):
    """A well-formed selection that matches no stored run (the REST API answers 404)."""


@dataclass(frozen=True)
class RunSelection:
    runs: tuple[int, ...] = ()
    job: int | None = None
    tag: str | None = None
    scenario: str | None = None

    @property
    def empty(self) -> bool:
        return not self.runs and self.job is None and self.tag is None and self.scenario is None

    def describe(self) -> str:
        parts = []
        if self.runs:
            parts.append("runs " + ",".join(map(str, self.runs)))
        if self.job is not None:
            parts.append(f"job {self.job}")
        if self.tag is not None:
            parts.append(f"tag {self.tag!r}")
        if self.scenario is not None:
            parts.append(f"scenario {self.scenario}")
        return " and ".join(parts)


def parse_run_ids(text: str | None, field: str = "runs") -> tuple[int, ...]:
    """`1,2,3` (spaces allowed, repeats dropped, order kept) → (1, 2, 3)."""
    if text is None or not text.strip():
        return ()
    ids = []
    for part in text.split(","):
        part = part.strip()
        if not (part.isascii() and part.isdigit() and len(part) <= 19) or not 1 <= int(part) <= MAX_ID:
            raise SpecError(field, text, "allowed: positive run ids separated by commas, e.g. 1,2,3")
        ids.append(int(part))
    return tuple(dict.fromkeys(ids))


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
        raise SpecError("selection", selection.describe(), f"{total} runs match; at most {MAX_RUNS} in one export")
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


def select_runs(db: Database, selection: RunSelection) -> list[ComparedRun]:
    return [ComparedRun.of(r) for r in select_records(db, selection)]


@dataclass(frozen=True)
class StoredRun:
    """A stored run's full record and its full-resolution series."""

    record: RunRecord
    series: RunSeries


def stored_runs(db: Database, selection: RunSelection) -> Iterator[StoredRun]:
    """The selection's runs with their series, in its order, read one at a time as they are taken (so that a
    thousand long runs are never all in memory)."""
    store = RunStore(db)
    for record in select_records(db, selection):
        channels, values = store.series(record.id)
        yield StoredRun(record, RunSeries(tuple(channels), values, scenario=record.scenario or {}))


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


def campaign_arrays(store: CampaignStore, record: CampaignRecord) -> ResultArrays:
    """A stored campaign's result rows (its samples and their metrics)."""
    return ResultArrays.from_records(record.layout, store.samples(record.id), store.metrics(record.id))


def campaign_records(db: Database, campaign_id: int, metric: str | None = None, table: str = "summary"
                     ) -> tuple[CampaignRecord, ResultArrays | None]:
    """A campaign's record and, when its export needs them (`needs_rows`), its result rows."""
    from wmrlab.reports.campaign_exports import needs_rows

    store = CampaignStore(db)
    record = store.get(campaign_id)
    return record, campaign_arrays(store, record) if needs_rows(record, metric, table) else None


def run_series(db: Database, run_id: int) -> RunSeries:
    """A run's full-resolution series with the metadata the .mat and JSON exports carry."""
    store = RunStore(db)
    record = store.get(run_id)
    channels, values = store.series(run_id)
    return RunSeries(tuple(channels), values, run=series_metadata(record), scenario=record.scenario or {})


def series_metadata(record) -> dict:
    """What a run's series export says of the run (a RunRecord): id, name, controller, gains, metrics, hashes."""
    return {"id": record.id, "name": record.name, "controller": record.controller, "gains": dict(record.gains),
            "metrics": dict(record.metrics), "diverged": record.diverged, "diverged_at": record.diverged_at,
            "scenario_hash": record.scenario_hash, "content_hash": record.content_hash, "tags": list(record.tags)}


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
                 ) -> tuple[TuningRecord | None, list[ComparedRun]]:
    """What a gains export shows: a tuning's record — by `tuning`, or by the selection's job when that job is a
    tuning — else the selected runs."""
    if tuning is not None or (selection.job is not None and not selection.runs
                              and JobStore(db).get(selection.job).kind == JobKind.TUNE):
        return tuning_for(db, tuning=tuning, job=selection.job if tuning is None else None), []
    return None, select_runs(db, selection)


def tuning_gain_set(record: TuningRecord) -> GainSet:
    if not record.best_gains:
        raise SpecError("tuning", record.id, "this tuning has no best gains yet")
    objective = str(record.spec.get("objective", "itae"))
    return GainSet(label=f"tuning {record.id}", controller=record.controller, gains=record.best_gains,
                   objective=record.best_objective, objective_name=_objective_title(objective),
                   meta={"tuning_id": record.id})


def run_gain_sets(runs: Sequence[ComparedRun], objective: str = "itae") -> list[GainSet]:
    """The gains of runs, each with its own value of `objective` (ITAE by default, as Tables 5.1, 5.2, 5.9)."""
    return [GainSet(label=label, controller=run.controller, gains=run.gains, objective=run.metrics.get(objective),
                    objective_name=_objective_title(objective), meta={"run_id": run.id})
            for run, label in zip(runs, run_labels(runs))]


def _objective_title(objective: str) -> str:
    return {"itae": "ITAE", "iae": "IAE", "ise": "ISE", "rms_epose": "RMS e_pose"}.get(objective, objective)
