"""/api/export: stored results as downloads — comparison and gain tables (CSV, Markdown, LaTeX, JSON), a run's
time series (CSV, JSON, MATLAB .mat), a tuning's history and figures (SVG, PDF, PNG) — with their media types
and file names.

The bytes are those of `wmrlab export` (both call `wmrlab.reports.exports`). `compare_download` and
`timeseries_download` also answer `GET /api/compare?format=…` and `GET /api/runs/{id}/timeseries?format=…`.
"""

from __future__ import annotations

from typing import Annotated, Literal

from fastapi import APIRouter, Path, Query, Response

from wmrlab.api.deps import ServicesDep
from wmrlab.api.schemas.common import ERRORS
from wmrlab.api.series_stream import streamed_download
from wmrlab.reports.exports import Export, export_gains, export_history, export_tables, export_timeseries
from wmrlab.reports.figures.campaign_catalog import CampaignLook
from wmrlab.reports.figures.export import export_campaign_figure, export_figure
from wmrlab.reports.stored_series import STREAMED_FORMATS, stream_timeseries
from wmrlab.reports.figures.render import FigureSize
from wmrlab.reports.figures.window import TimeWindow
from wmrlab.core.metrics import METRIC_NAMES, REALISM_METRIC_NAMES
from wmrlab.db.selection import (campaign_records, figure_records, gain_records, run_blocks, select_records,
                                 stored_run, tuning_for)
from wmrlab.records.selection import RunSelection, SelectionError, parse_run_ids
from wmrlab.reports.run_series import run_series

router = APIRouter(prefix="/api/export", tags=["exports"])

TableFormat = Literal["csv", "markdown", "latex", "json"]
SeriesFormat = Literal["csv", "json", "mat"]
Id = Annotated[int | None, Query(ge=1, le=2**62)]
Runs = Annotated[str | None, Query(max_length=20000, description="Run ids in row order, e.g. 3,1,2")]
Tag = Annotated[str | None, Query(min_length=1, max_length=64)]
ScenarioHash = Annotated[str | None, Query(min_length=6, max_length=64, pattern="^[0-9a-f]+$",
                                           description="A scenario hash or its first 6+ hex digits")]
Metrics = Annotated[str | None, Query(max_length=1000, description="rms (default), itae, iae, ise, …")]
Grouping = Annotated[Literal["controller", "scenario"] | None, Query(
    description="Time figures as each group's mean ± 1σ: a controller's runs on one reference, or on one scenario")]
Precision = Annotated[int, Query(ge=0, le=12, description="Decimals of the values")]
CampaignMetric = Literal[METRIC_NAMES + REALISM_METRIC_NAMES]  # type: ignore[valid-type]
_RESPONSES = {404: ERRORS[404], 422: ERRORS[422], 200: {"content": {
    "text/csv": {}, "text/markdown": {}, "application/x-latex": {}, "application/json": {}}}}


def download(export: Export) -> Response:
    return Response(export.content, media_type=export.media_type,
                    headers={"Content-Disposition": f'attachment; filename="{export.filename}"'})


def _selection(runs: str | None, job: int | None, tag: str | None, scenario: str | None) -> RunSelection:
    return RunSelection(runs=parse_run_ids(runs), job=job, tag=tag, scenario=scenario)


def compare_download(services, *, runs: str | None = None, job: int | None = None, tag: str | None = None,
                     scenario: str | None = None, metrics: str | None = None, group_by: str | None = None,
                     reduction: str = "auto", label_by: str = "auto", fmt: str = "markdown",
                     precision: int = 4) -> Response:
    selection = _selection(runs, job, tag, scenario)
    return download(export_tables(select_records(services.db, selection), selection, metrics=metrics,
                                  group_by=group_by, reduction=reduction, label_by=label_by, fmt=fmt,
                                  precision=precision))


def timeseries_download(services, run_id: int, *, fmt: str = "csv", channels: str | None = None,
                        precision: int | None = None) -> Response:
    """CSV and JSON streamed (a long run is never whole in memory), the same bytes as `wmrlab export`."""
    if fmt in STREAMED_FORMATS:
        return streamed_download(stream_timeseries(*run_blocks(services.db, run_id), fmt=fmt, channels=channels,
                                                   precision=precision))
    return download(export_timeseries(run_series(stored_run(services.db, run_id)), fmt=fmt, channels=channels,
                                      precision=precision))


@router.get("/tables", responses=_RESPONSES)
def tables(
    services: ServicesDep, runs: Runs = None, job: Id = None, tag: Tag = None, scenario: ScenarioHash = None,
    metrics: Metrics = None, group_by: Literal["scenario"] | None = None,
    reduction: Literal["auto", "first", "best", "none"] = "auto",
    label_by: Literal["auto", "controller", "name"] = "auto", format: TableFormat = "markdown",
    precision: Precision = 4,
) -> Response:
    """Comparison tables as in Tables 5.10–5.15: rows = runs, best value per column, "reduced by %" rows."""
    return compare_download(services, runs=runs, job=job, tag=tag, scenario=scenario, metrics=metrics,
                            group_by=group_by, reduction=reduction, label_by=label_by, fmt=format,
                            precision=precision)


@router.get("/gains", responses=_RESPONSES)
def gains(
    services: ServicesDep, runs: Runs = None, job: Id = None, tag: Tag = None, scenario: ScenarioHash = None,
    tuning: Id = None, objective: Annotated[str, Query(max_length=32)] = "itae", format: TableFormat = "markdown",
    precision: Precision = 4,
) -> Response:
    """Gain tables in the layout of Tables 5.1, 5.2 and 5.9: a tuning's best gains, or the selected runs'."""
    selection = _selection(runs, job, tag, scenario)
    if tuning is None and selection.empty:
        raise SelectionError("selection", None, "name a tuning, or runs by runs, job, tag or scenario")
    return download(export_gains(*gain_records(services.db, selection, tuning), selection, objective=objective,
                                 fmt=format, precision=precision))


@router.get("/history", responses=_RESPONSES)
def history(services: ServicesDep, tuning: Id = None, job: Id = None, format: TableFormat = "csv",
            precision: Precision = 4) -> Response:
    """A tuning's per-generation history (by tuning id or by its job's id)."""
    return download(export_history(tuning_for(services.db, tuning=tuning, job=job), fmt=format,
                                   precision=precision))


@router.get("/timeseries/{run_id}", responses={**_RESPONSES, 200: {"content": {
    "text/csv": {}, "application/json": {}, "application/x-matlab-data": {}}}})
def timeseries(
    services: ServicesDep, run_id: Annotated[int, Path(ge=1, le=2**62)], format: SeriesFormat = "csv",
    channels: Annotated[str | None, Query(max_length=1000, description="Comma-separated; default all")] = None,
    precision: Annotated[int | None, Query(ge=0, le=12, description="Decimals; default full precision")] = None,
) -> Response:
    """One run's signals at full resolution; `mat` is a MATLAB file of column vectors and metadata."""
    return timeseries_download(services, run_id, fmt=format, channels=channels, precision=precision)


@router.get("/figure", responses={**_RESPONSES, 503: ERRORS[503], 200: {"content": {
    "image/svg+xml": {}, "application/pdf": {}, "image/png": {}, "application/json": {}, "application/zip": {}}}})
def figure(
    services: ServicesDep, runs: Runs = None, job: Id = None, tag: Tag = None, scenario: ScenarioHash = None,
    tuning: Id = None, campaign: Id = None,
    kind: Annotated[str | None, Query(max_length=200, description="path (default), errors, velocities, torques; "
                                      "convergence, pareto (a tuning's); sweep, heatmap, box, scatter (a "
                                      "campaign's, all by default); several comma-separated or all (a .zip)")] = None,
    format: Literal["svg", "pdf", "png", "json"] = "svg",
    width: Annotated[str, Query(max_length=16, description="single (88.9 mm), double (181.9 mm) or mm")] = "double",
    height: Annotated[float | None, Query(ge=20, le=1000, description="mm")] = None,
    dpi: Annotated[int, Query(ge=50, le=1200, description="PNG resolution")] = 300,
    t0: Annotated[float | None, Query(ge=0, le=1e9, description="Time window from [s]")] = None,
    t1: Annotated[float | None, Query(ge=0, le=1e9, description="Time window until [s]")] = None,
    group: Grouping = None,
    metric: CampaignMetric | None = None, statistic: Annotated[str, Query(max_length=8)] = "mean",
    relative: bool = False, log: bool = False, shared: bool = False,
) -> Response:
    """A figure as the dashboard draws it, rendered server-side (Chromium) at a printed size; a campaign's with
    the look its page chose (`metric`, the sweep `relative` or on a `log` axis, the heat maps' `statistic` and
    `shared` colour scale)."""
    size = FigureSize(width, height, dpi)
    if campaign is not None:
        record, read_rows = campaign_records(services.db, campaign)
        return download(export_campaign_figure(
            record, read_rows, lambda limit: services.campaigns.sample_rows(record, limit), kinds=kind or "all",
            metric=metric, look=CampaignLook(relative=relative, log=log, statistic=statistic, shared=shared),
            fmt=format, size=size))
    kind = kind or ("convergence" if tuning is not None else "path")
    selection = _selection(runs, job, tag, scenario)
    if tuning is None and selection.empty:
        raise SelectionError("selection", None, "name runs by runs, job, tag or scenario, or a tuning")
    return download(export_figure(*figure_records(services.db, selection, tuning), selection, kinds=kind, fmt=format,
                                  size=size, window=TimeWindow(t0, t1), group=group))
