"""A paper's path figure (`export_figure`, behind `wmrlab export figure` and GET /api/export/figure) spans the
whole stored run whatever time window the view hands along (the time figures keep it), and SVG, PDF and PNG
carry no title: the caption belongs to the paper."""

from __future__ import annotations

import io
import json
import zipfile

import pytest
from typer.testing import CliRunner

from tests.reports.stored import _run_queued
from wmrlab.cli.main import app
from wmrlab.db import Database
from wmrlab.db.job_states import JobKind
from wmrlab.db.migrate import upgrade
from wmrlab.db.repositories import JobStore, RunStore
from wmrlab.db.selection import stored_runs
from wmrlab.jobs.submission import Labels, simulate_payload, simulation_specs, submit
from wmrlab.records.selection import RunSelection
from wmrlab.reports.figures import render
from wmrlab.reports.figures.export import export_figure
from wmrlab.reports.figures.window import TimeWindow

WINDOW = TimeWindow(0.2, 0.8)


@pytest.fixture(scope="module")
def stored(tmp_path_factory):
    db = Database(f"sqlite:///{tmp_path_factory.mktemp('paper') / 'wmrlab.sqlite'}")
    upgrade(db)
    jobs, runs = JobStore(db), RunStore(db)
    payload = simulate_payload(simulation_specs({"duration": 1.0, "trajectory": {"type": "circle"}}, ["bsc"]),
                               Labels())
    job, _ = submit(jobs, runs, JobKind.SIMULATE, payload, max_attempts=1)
    _run_queued(db)
    (run_id,) = jobs.get(job.id).result["run_ids"]
    channels, values = runs.series(run_id)
    yield db, run_id, {c: values[:, i] for i, c in enumerate(channels)}
    db.dispose()


def _path(figure: dict, run_id: int) -> dict:
    return next(t for t in figure["data"] if t["meta"].get("run") == run_id)


def _spans_the_whole_run(figure: dict, run_id: int, series: dict) -> None:
    path = _path(figure, run_id)
    assert (path["x"][0], path["y"][0]) == (series["x"][0], series["y"][0])
    assert (path["x"][-1], path["y"][-1]) == (series["x"][-1], series["y"][-1])


def test_the_path_spans_the_whole_run_and_the_time_figures_keep_the_window(stored):
    db, run_id, series = stored
    export = export_figure(stored_runs(db, RunSelection(runs=(run_id,))), None, RunSelection(runs=(run_id,)),
                           kinds="path,errors", fmt="json", window=WINDOW)
    with zipfile.ZipFile(io.BytesIO(export.content)) as archive:
        path, errors = (json.loads(archive.read(n)) for n in sorted(archive.namelist(), reverse=True))
    _spans_the_whole_run(path, run_id, series)
    assert series["t"][0] < WINDOW.start and series["t"][-1] > WINDOW.end  # the window cuts the run
    times = [t for trace in errors["data"] for t in trace["x"]]
    assert WINDOW.start <= min(times) and max(times) <= WINDOW.end


def test_the_command_line_export_of_the_path_spans_the_whole_run(stored):
    db, run_id, series = stored
    result = CliRunner().invoke(app, ["export", "figure", "--db", db.url, "--runs", str(run_id), "--kind", "path",
                                      "--from", "0.2", "--to", "0.8", "--format", "json"])
    assert result.exit_code == 0, (result.output, result.exception)
    _spans_the_whole_run(json.loads(result.stdout_bytes), run_id, series)


def test_a_rendered_path_has_no_title(stored, monkeypatch):
    db, run_id, series = stored
    handed = []
    monkeypatch.setattr(render, "render_images", lambda jobs: handed.extend(jobs) or [b"<svg/>"] * len(jobs))
    export_figure(stored_runs(db, RunSelection(runs=(run_id,))), None, RunSelection(runs=(run_id,)),
                  kinds="path", fmt="svg", window=WINDOW)
    ((figure, fmt, *_),) = handed
    assert fmt == "svg" and "title" not in figure["layout"]
    assert figure["layout"]["xaxis"]["title"]["text"] == "x [m]"  # the axes keep their titles
    _spans_the_whole_run(figure, run_id, series)
