"""`wmrlab.open(db_url)`: the same as `wmrlab.connect` over a database, without a running service.

Reading (runs, compare, export) needs nothing else; a submitted job waits in the database's queue until a
`wmrlab serve` or `wmrlab worker` on the same database runs it.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from wmrlab.errors import UsageError
from wmrlab.lab.client import EXPORTS, wait_for
from wmrlab.lab.inputs import Source, scenario_spec, tuning_spec
from wmrlab.lab.tables import comparison_frame, runs_frame

if TYPE_CHECKING:
    import pandas as pd


class Store:
    """A wmrlab database read and written directly, with the methods of `Client`; make one with `open`.

    Parameters
    ----------
    url : str
        The database's URL, ``sqlite:///PATH`` or ``postgresql+psycopg://USER:PASSWORD@HOST/DB``; its schema
        must be current (`wmrlab db upgrade`).
    """

    def __init__(self, url: str):
        from wmrlab.db.engine import connect_existing
        from wmrlab.db.migrate import check_schema

        self.url = url
        self.db = connect_existing(url, create_with=f"wmrlab db upgrade --db {url}")
        check_schema(self.db)

    def submit(self, scenario: Source | None = None, *, controllers: Sequence[str] | None = None,
               gains: Mapping[str, Mapping[str, float]] | None = None, tune: Source | None = None,
               name: str | None = None, tags: Sequence[str] = (), force: bool = False) -> int:
        """Queue a simulation or a tuning as the service's `POST /api/jobs` does; the arguments and the result
        are `Client.submit`'s. A `wmrlab serve` or `wmrlab worker` on the same database runs the job."""
        from wmrlab.db.repositories import JobStore, RunStore
        from wmrlab.db.job_states import JobKind
        from wmrlab.jobs.submission import Labels, simulate_payload, simulation_specs, submit, tune_payload

        if (scenario is None) == (tune is None):
            raise UsageError("submit: give a scenario to simulate or tune=SPEC, not both")
        labels = Labels(name=name, tags=list(tags), notes=None)
        if tune is not None:
            kind, payload = JobKind.TUNE, tune_payload(tuning_spec(tune), labels)
        else:
            specs = simulation_specs(scenario_spec(scenario).model_dump(mode="json"),
                                     list(controllers) if controllers else None,
                                     {c: dict(g) for c, g in gains.items()} if gains else None)
            kind, payload = JobKind.SIMULATE, simulate_payload(specs, labels, force)
        job, _ = submit(JobStore(self.db), RunStore(self.db), kind, payload, max_attempts=3)
        return job.id

    def job(self, job_id: int) -> dict:
        """The job's id, kind, status, progress, error and run ids (see `Client.job`)."""
        from wmrlab.db.repositories import JobStore

        job = JobStore(self.db).get(job_id)
        return {"id": job.id, "kind": job.kind, "status": job.status, "progress": job.progress,
                "error": job.error, "run_ids": job.run_ids}

    def wait(self, job_id: int, timeout: float = 600.0, poll: float = 0.25) -> dict:
        """Wait until a server or worker on this database has finished the job; as `Client.wait`."""
        return wait_for(self.job, job_id, timeout, poll, " (is a `wmrlab worker` running on this database?)")

    def runs(self, *, tag: str | None = None, controller: str | None = None, job: int | None = None,
             trajectory: str | None = None, sort: str = "id", limit: int = 500) -> pd.DataFrame:
        """The stored runs that match every filter given, as a DataFrame indexed by run id; as `Client.runs`."""
        from wmrlab.db.repositories import RunFilter, RunStore

        where = RunFilter(controller=controller, trajectory=trajectory, tag=tag, job_id=job)
        records, _ = RunStore(self.db).list(where, sort=sort, limit=limit)
        return runs_frame([r.as_dict() for r in records])

    def compare(self, ids: Sequence[int]) -> pd.DataFrame:
        """The runs' metrics side by side, the best run per metric in `.attrs["best"]`; as `Client.compare`."""
        from wmrlab.core.gains import CONTROLLER_LABELS
        from wmrlab.reports.best_run import compare
        from wmrlab.db.records import RUN_METRICS
        from wmrlab.db.repositories import RunStore

        table = compare(RunStore(self.db).get_many(list(ids)), list(RUN_METRICS))
        return comparison_frame({
            "runs": [{"id": r.id, "label": CONTROLLER_LABELS.get(r.controller, r.controller),
                      "controller": r.controller, "values": {m: r.metrics.get(m) for m in table.metrics}}
                     for r in table.runs],
            "best": table.best, "improvement": table.improvement})

    def controller(self, *, run: int | None = None, tuning: int | None = None,
                   gains: Mapping[str, float] | None = None, output: str = "torque"):
        """The stepping runtime of a stored run (its scenario and gains) or tuning (its first scenario with the
        best gains); as `wmrlab.controller`."""
        from wmrlab.deploy import stored_runtime

        return stored_runtime(self.db, run=run, tuning=tuning, gains=gains, output=output)

    def export(self, what: str = "tables", *, run: int | None = None, path: str | Path | None = None,
               **params: str | int | float | None) -> bytes:
        """What `wmrlab export WHAT --db …` writes, with the command's options by name; as `Client.export`."""
        from wmrlab.db.selection import gain_records, select_records, stored_run, tuning_for
        from wmrlab.records.selection import RunSelection, parse_run_ids
        from wmrlab.reports import exports
        from wmrlab.reports.run_series import run_series

        if what not in EXPORTS:
            raise UsageError(f"export: got {what!r}; allowed: {', '.join(EXPORTS)}")
        fmt = params.pop("format", None)
        options = {"fmt": fmt} if fmt is not None else {}
        if what == "timeseries":
            result = exports.export_timeseries(run_series(stored_run(self.db, run)), **options, **params)
        elif what == "history":
            which = {k: params.pop(k, None) for k in ("tuning", "job")}
            result = exports.export_history(tuning_for(self.db, **which), **options, **params)
        else:
            picked = {k: params.pop(k, None) for k in ("runs", "job", "tag", "scenario")}
            selection = RunSelection(runs=parse_run_ids(picked["runs"]), job=picked["job"], tag=picked["tag"],
                                     scenario=picked["scenario"])
            if what == "tables":
                result = exports.export_tables(select_records(self.db, selection), selection, **options, **params)
            else:
                records = gain_records(self.db, selection, params.pop("tuning", None))
                result = exports.export_gains(*records, selection, **options, **params)
        if path is not None:
            Path(path).write_bytes(result.content)
        return result.content


def open(url: str) -> Store:  # noqa: A001 - `wmrlab.open(db_url)`, as `wmrlab.connect(url)`
    """Open a wmrlab database without a running service.

    Parameters
    ----------
    url : str
        ``sqlite:///PATH`` or ``postgresql+psycopg://…``; a SQLite file that is not there is an error
        (nothing is created: `wmrlab db upgrade` creates one).

    Returns
    -------
    Store
        With the methods of `Client`: reading needs nothing else, and a submitted job waits in the queue until
        a `wmrlab serve` or `wmrlab worker` on the same database runs it.

    Examples
    --------
    >>> import wmrlab
    >>> store = wmrlab.open("sqlite:///db/wmrlab.sqlite")  # doctest: +SKIP
    >>> store.runs(tag="paper")  # doctest: +SKIP
    """
    return Store(url)
