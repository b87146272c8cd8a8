"""`wmrlab export tables|gains|timeseries|history|campaign|benchmark|figure`: stored results as CSV, Markdown,
LaTeX, JSON, .mat, and figures as SVG, PDF, PNG; `wmrlab export mjcf`: a robot preset as a MuJoCo model.

Reads the local database (`--db URL`, default the service's `WMRLAB_DATABASE_URL` or `db/wmrlab.sqlite`) or
asks a running service (`--server URL`, over its REST API); writes to stdout or `-o FILE`. Without
`--format` the format follows the suffix of `-o` (.csv .md .tex .json .mat), else the command's default.
"""

from __future__ import annotations

import sys
from pathlib import Path

import typer

from wmrlab.cli.groups import command_group
from wmrlab.cli.output import write_output
from wmrlab.errors import SpecError, UsageError, WmrlabError

app = command_group("Export stored runs, gains, time series and tuning histories for papers and MATLAB.")


DB = typer.Option(None, "--db", help="Database URL (default: the service's, WMRLAB_DATABASE_URL).")
SERVER = typer.Option(None, "--server", help="A running service to ask instead, e.g. http://127.0.0.1:8000.")
TOKEN = typer.Option(None, "--token", envvar="WMRLAB_TOKEN",
                     help="API token for --server when it requires one [WMRLAB_TOKEN].")
OUTPUT = typer.Option(None, "--output", "-o", help="Write to this file instead of stdout.")
PRECISION = typer.Option(4, "--precision", "-p", help="Decimals of the values (percentages keep 2).")
RUNS = typer.Option(None, "--runs", help="Run ids, comma-separated, in the order of the rows (e.g. 3,1,2).")
JOB = typer.Option(None, "--job", help="The runs of this job.")
TAG = typer.Option(None, "--tag", help="The runs with this tag.")
SCENARIO = typer.Option(None, "--scenario", help="The runs of this scenario (hash or a prefix of ≥ 6 digits).")


def _format(fmt: str | None, output: Path | None, default: str) -> str:
    from wmrlab.reports.render import SUFFIXES

    if fmt is not None:
        return fmt
    by_suffix = {suffix: fmt for fmt, suffix in SUFFIXES.items()} | {".markdown": "markdown", ".txt": "markdown"}
    if output is not None and output.suffix.lower() in by_suffix:
        return by_suffix[output.suffix.lower()]
    return default


def _selection(runs: str | None, job: int | None, tag: str | None, scenario: str | None):
    from wmrlab.records.selection import RunSelection, parse_run_ids

    return RunSelection(runs=parse_run_ids(runs), job=job, tag=tag, scenario=scenario)


def _source(db: str | None, server: str | None):
    """The local Database, or None when the request goes to `server`."""
    if db is not None and server is not None:
        raise SpecError("--server", server, "give either --db or --server, not both")
    if server is not None:
        return None
    from wmrlab.cli.db import upgrade_hint
    from wmrlab.db.engine import connect_existing
    from wmrlab.db.migrate import check_schema
    from wmrlab.settings import Settings

    # An export never creates a database: a SQLite file that is not there is one error line.
    database = connect_existing(db or Settings().database_url, create_with=upgrade_hint(db))
    check_schema(database)
    return database


def _emit(export, output: Path | None) -> None:
    if output is not None:
        write_output(output, export.content)
        typer.echo(f"wrote {output} ({len(export.content)} bytes, {export.media_type.split(';')[0]})", err=True)
        return
    if export.media_type.startswith("application/x-matlab") and sys.stdout.isatty():
        raise SpecError("--output", None, "a .mat file is binary; write it with -o FILE.mat or redirect stdout")
    sys.stdout.flush()
    sys.stdout.buffer.write(export.content)
    sys.stdout.buffer.flush()


def _remote(server: str, token: str | None, path: str, params: dict):
    """GET an export route of a running service; its error body becomes this command's error line (a request
    the service refused, 4xx, is a usage error; no answer or a 5xx a failure)."""
    import httpx

    from wmrlab.reports.exports import Export

    url = server.rstrip("/") + path
    headers = {"Authorization": f"Bearer {token}"} if token else {}
    try:
        response = httpx.get(url, params={k: v for k, v in params.items() if v is not None}, headers=headers,
                             timeout=300)
    except httpx.HTTPError as exc:
        raise WmrlabError(f"server {server}: {exc}") from None
    if response.status_code >= 400:
        error = UsageError if response.status_code < 500 else WmrlabError
        raise error(f"server {server}: {_error_text(response)}")
    disposition = response.headers.get("content-disposition", "")
    filename = disposition.split("filename=", 1)[1].strip('"') if "filename=" in disposition else ""
    return Export(response.content, response.headers.get("content-type", ""), filename)


def _error_text(response) -> str:
    """`field: got value; message` for each error of a {"detail": [...]} body, else the status line."""
    try:
        detail = response.json()["detail"]
        return "; ".join(f"{e['field']}: got {e.get('value')!r}; {e['message']}" if e.get("value") is not None
                         else f"{e['field']}: {e['message']}" for e in detail)
    except (ValueError, KeyError, TypeError):
        return f"HTTP {response.status_code} {response.reason_phrase}"


@app.command("tables")
def tables_command(
    runs: str | None = RUNS, job: int | None = JOB, tag: str | None = TAG, scenario: str | None = SCENARIO,
    metrics: str | None = typer.Option(None, "--metrics", "-m", help="Columns, comma-separated: rms (e_x, e_y, "
                                       "e_theta, e_pose; the default), itae, iae, ise, peak_epose, "
                                       "settling_time, peak_torque, control_energy, …, realism (peak "
                                       "current and voltage, electrical energy, limit-active fractions: "
                                       "added by default when a run has the realism layers)"),
    group_by: str | None = typer.Option(None, "--group-by", help="`scenario`: one table per scenario."),
    reduction: str = typer.Option("auto", "--reduction", help="Reduction rows: auto (first over second for "
                                  "two runs, best over each other run for more), first, best, none."),
    label_by: str = typer.Option("auto", "--label-by", help="Row labels: auto (name, else controller), "
                                 "controller, name."),
    fmt: str | None = typer.Option(None, "--format", "-f", help="csv, markdown (default), latex, json."),
    precision: int = PRECISION, output: Path | None = OUTPUT, db: str | None = DB, server: str | None = SERVER,
    token: str | None = TOKEN,
) -> None:
    """Thesis-style comparison tables (Tables 5.10–5.15): rows = runs, best value per column, reduction %."""
    fmt = _format(fmt, output, "markdown")
    selection = _selection(runs, job, tag, scenario)
    database = _source(db, server)
    if database is None:
        export = _remote(server, token, "/api/export/tables", {
            "runs": runs, "job": job, "tag": tag, "scenario": scenario, "metrics": metrics, "group_by": group_by,
            "reduction": reduction, "label_by": label_by, "format": fmt, "precision": precision})
    else:
        from wmrlab.reports.exports import export_tables
        from wmrlab.db.selection import select_records

        export = export_tables(select_records(database, selection), selection, metrics=metrics, group_by=group_by, reduction=reduction,
                               label_by=label_by, fmt=fmt, precision=precision)
    _emit(export, output)


@app.command("gains")
def gains_command(
    runs: str | None = RUNS, job: int | None = JOB, tag: str | None = TAG, scenario: str | None = SCENARIO,
    tuning: int | None = typer.Option(None, "--tuning", help="A tuning's best gains and objective."),
    objective: str = typer.Option("itae", "--objective", help="For runs: the metric shown as the objective."),
    fmt: str | None = typer.Option(None, "--format", "-f", help="csv, markdown (default), latex, json."),
    precision: int = PRECISION, output: Path | None = OUTPUT, db: str | None = DB, server: str | None = SERVER,
    token: str | None = TOKEN,
) -> None:
    """Gain tables in the layout of Tables 5.1, 5.2 and 5.9, with the objective value."""
    fmt = _format(fmt, output, "markdown")
    selection = _selection(runs, job, tag, scenario)
    if tuning is None and selection.empty:
        from wmrlab.records.selection import SelectionError

        raise SelectionError("selection", None, "name a tuning with --tuning, or runs with --runs, --job, --tag, "
                        "--scenario")
    database = _source(db, server)
    if database is None:
        export = _remote(server, token, "/api/export/gains", {
            "runs": runs, "job": job, "tag": tag, "scenario": scenario, "tuning": tuning, "objective": objective,
            "format": fmt, "precision": precision})
    else:
        from wmrlab.reports.exports import export_gains
        from wmrlab.db.selection import gain_records

        export = export_gains(*gain_records(database, selection, tuning), selection, objective=objective, fmt=fmt,
                              precision=precision)
    _emit(export, output)


@app.command("timeseries")
def timeseries_command(
    run: int = typer.Argument(..., metavar="RUN", help="Run id."),
    channels: str | None = typer.Option(None, "--channels", help="Channels, comma-separated (t always "
                                        "first); default all. e_pose is computed from e_x and e_y."),
    fmt: str | None = typer.Option(None, "--format", "-f", help="csv (default), json, mat."),
    precision: int | None = typer.Option(None, "--precision", "-p", help="Decimals; default: every value "
                                         "in full (round-trip) precision."),
    output: Path | None = OUTPUT, db: str | None = DB, server: str | None = SERVER,
    token: str | None = TOKEN,
) -> None:
    """One run's signals at full resolution, as CSV or as a MATLAB .mat to plot beside Simulink output."""
    fmt = _format(fmt, output, "csv")
    database = _source(db, server)
    if database is None:
        export = _remote(server, token, f"/api/export/timeseries/{run}",
                         {"format": fmt, "channels": channels, "precision": precision})
    else:
        from wmrlab.reports.exports import export_timeseries
        from wmrlab.db.selection import stored_run
        from wmrlab.reports.run_series import run_series

        export = export_timeseries(run_series(stored_run(database, run)), fmt=fmt, channels=channels, precision=precision)
    _emit(export, output)


@app.command("history")
def history_command(
    tuning: int | None = typer.Option(None, "--tuning", help="Tuning id."),
    job: int | None = typer.Option(None, "--job", help="The tuning run by this job."),
    fmt: str | None = typer.Option(None, "--format", "-f", help="csv (default), markdown, latex, json."),
    precision: int = PRECISION, output: Path | None = OUTPUT, db: str | None = DB, server: str | None = SERVER,
    token: str | None = TOKEN,
) -> None:
    """A tuning's per-generation history: best, mean and worst objective and the best gains so far."""
    fmt = _format(fmt, output, "csv")
    if tuning is None and job is None:
        from wmrlab.records.selection import SelectionError

        raise SelectionError("tuning", None, "name a tuning with --tuning ID or its job with --job ID")
    database = _source(db, server)
    if database is None:
        export = _remote(server, token, "/api/export/history",
                         {"tuning": tuning, "job": job, "format": fmt, "precision": precision})
    else:
        from wmrlab.reports.exports import export_history
        from wmrlab.db.selection import tuning_for

        export = export_history(tuning_for(database, tuning=tuning, job=job), fmt=fmt, precision=precision)
    _emit(export, output)


@app.command("campaign")
def campaign_command(
    campaign: int | None = typer.Argument(None, metavar="[CAMPAIGN]", help="Campaign id (stored by the service)."),
    file: Path | None = typer.Option(None, "--file", help="Read a result of `wmrlab campaign --out FILE` instead."),
    table: str = typer.Option("summary", "--table", "-t", help="summary (default), band, points, samples."),
    metric: str | None = typer.Option(None, "--metric", "-m", help="Summarise this metric instead of the "
                                      "campaign's (rms_epose, itae, peak_torque, …)."),
    statistic: str = typer.Option("mean", "--statistic", help="For --table points: the statistic per point."),
    fmt: str | None = typer.Option(None, "--format", "-f", help="csv (default), markdown, latex, json."),
    precision: int = PRECISION, output: Path | None = OUTPUT, db: str | None = DB, server: str | None = SERVER,
    token: str | None = TOKEN,
) -> None:
    """A robustness campaign's summary per controller, band crossing, grid points or samples."""
    from wmrlab.campaigns.result_file import load_result_file
    from wmrlab.reports.campaign_exports import export_campaign
    from wmrlab.reports.campaign_tables import render_campaign
    from wmrlab.reports.exports import Export

    fmt = _format(fmt, output, "csv")
    if (campaign is None) == (file is None):
        from wmrlab.records.selection import SelectionError

        raise SelectionError("campaign", campaign, "name a stored campaign by its id, or a result file with --file")
    if file is not None:
        result = load_result_file(file)
        rows = list(result.arrays.rows()) if table == "samples" else None
        export = Export(*render_campaign(table, result.summary_of(metric), rows, fmt=fmt, precision=precision,
                                         name=result.name, statistic=statistic))
    elif (database := _source(db, server)) is None:
        export = _remote(server, token, f"/api/campaigns/{campaign}/export", {
            "table": table, "format": fmt, "precision": precision, "metric": metric, "statistic": statistic})
    else:
        from wmrlab.db.selection import campaign_records

        export = export_campaign(*campaign_records(database, campaign), table=table, fmt=fmt,
                                 precision=precision, metric=metric, statistic=statistic)
    _emit(export, output)


@app.command("benchmark")
def benchmark_command(
    benchmark: str = typer.Argument(..., metavar="ID|FILE", help="A stored benchmark's id, or a result file "
                                    "written by `wmrlab benchmark SPEC -o FILE`."),
    table: str = typer.Option("all", "--table", "-t", help="leaderboard, optimizers (their significance tests), "
                              "controllers (theirs, per scenario) or all (default)."),
    fmt: str | None = typer.Option(None, "--format", "-f", help="csv, md (markdown, the default), latex, json."),
    precision: int = PRECISION, output: Path | None = OUTPUT, db: str | None = DB, server: str | None = SERVER,
    token: str | None = TOKEN,
) -> None:
    """A fair benchmark's leaderboard and significance tests (Friedman, Wilcoxon with Holm) as thesis tables."""
    from wmrlab.cli.benchmark_export import export_benchmark_file, export_stored_benchmark, table_format

    fmt = table_format(_format(fmt, output, "markdown"))
    path = Path(benchmark)
    if path.is_file():
        export = export_benchmark_file(path, table, fmt, precision)
    elif not benchmark.isdigit():
        raise SpecError("ID|FILE", benchmark, "a stored benchmark's id (digits) or an existing result file")
    elif (database := _source(db, server)) is None:
        export = _remote(server, token, f"/api/benchmarks/{benchmark}/export",
                         {"table": table, "format": fmt, "precision": precision})
    else:
        export = export_stored_benchmark(database, int(benchmark), table, fmt, precision)
    _emit(export, output)


@app.command("figure")
def figure_command(
    runs: str | None = RUNS, job: int | None = JOB, tag: str | None = TAG, scenario: str | None = SCENARIO,
    tuning: int | None = typer.Option(None, "--tuning", help="A tuning's figures: convergence, pareto (NSGA-II)."),
    campaign: int | None = typer.Option(None, "--campaign", help="A campaign's figures: sweep, heatmap, box, "
                                        "scatter (those it has: all)."),
    kind: str | None = typer.Option(None, "--kind", "-k", help="path (default), errors, velocities, torques; "
                                    "convergence, pareto; sweep, heatmap, box, scatter; several comma-separated "
                                    "or all (a .zip)."),
    metric: str | None = typer.Option(None, "--metric", help="A campaign's figures of this metric (default: "
                                      "its spec's)."),
    statistic: str = typer.Option("mean", "--statistic", help="A campaign's heat maps: mean, p50, p95, …"),
    relative: bool = typer.Option(False, "--relative", help="A campaign's sweep relative to its first value."),
    log_x: bool = typer.Option(False, "--log-x", help="A campaign's sweep on a log axis of the swept quantity."),
    shared: bool = typer.Option(False, "--shared-scale", help="A campaign's heat maps on one colour scale."),
    fmt: str | None = typer.Option(None, "--format", "-f", help="svg (default), pdf, png, json (Plotly's)."),
    width: str = typer.Option("double", "--width", help="single (88.9 mm), double (181.9 mm) or mm."),
    height: float | None = typer.Option(None, "--height", help="mm; default: a height that suits the kind."),
    dpi: int = typer.Option(300, "--dpi", help="Resolution of a PNG."),
    t0: float | None = typer.Option(None, "--from", help="Time window: from t0 [s] (e.g. after the transient)."),
    t1: float | None = typer.Option(None, "--to", help="Time window: until t1 [s]."),
    group: str | None = typer.Option(None, "--group", help="Time figures as each group's mean ± 1σ: controller "
                                     "(a controller's runs on one reference) or scenario (on one scenario)."),
    output: Path | None = OUTPUT, db: str | None = DB, server: str | None = SERVER, token: str | None = TOKEN,
) -> None:
    """Figures of stored runs as drawn by the dashboard, rendered server-side (Chromium) at journal widths."""
    from wmrlab.reports.figures.export import export_figure
    from wmrlab.reports.figures.render import FigureSize
    from wmrlab.reports.figures.window import TimeWindow
    from wmrlab.db.selection import figure_records
    from wmrlab.records.selection import SelectionError

    suffix = output.suffix.lower().lstrip(".") if output is not None else ""
    fmt = fmt or (suffix if suffix in ("svg", "pdf", "png", "json") else "svg")
    size, window = FigureSize(width, height, dpi), TimeWindow(t0, t1)
    if campaign is not None:
        look = dict(metric=metric, statistic=statistic, relative=relative, log=log_x, shared=shared)
        _emit(_campaign_figure(campaign, kind or "all", fmt, size, look, db, server, token), output)
        return
    kind = kind or ("convergence" if tuning is not None else "path")
    selection = _selection(runs, job, tag, scenario)
    if tuning is None and selection.empty:
        raise SelectionError("selection", None, "name runs with --runs, --job, --tag or --scenario, or --tuning")
    if output is None and fmt != "svg" and fmt != "json" and sys.stdout.isatty():
        raise SpecError("--output", None, f"a {fmt} file is binary; write it with -o FILE.{fmt}")
    database = _source(db, server)
    if database is None:
        export = _remote(server, token, "/api/export/figure", {
            "runs": runs, "job": job, "tag": tag, "scenario": scenario, "tuning": tuning, "kind": kind,
            "format": fmt, "width": width, "height": height, "dpi": dpi, "t0": t0, "t1": t1, "group": group})
    else:
        export = export_figure(*figure_records(database, selection, tuning), selection, kinds=kind, fmt=fmt,
                               size=size, window=window, group=group)
    _emit(export, output)


def _campaign_figure(campaign: int, kind: str, fmt: str, size, look: dict, db: str | None, server: str | None,
                     token: str | None):
    """A stored campaign's figures, as its page draws them, from the local database or from `server`."""
    from wmrlab.reports.figures.campaign_catalog import CampaignLook
    from wmrlab.reports.figures.export import export_campaign_figure

    metric = look.pop("metric")
    if (database := _source(db, server)) is None:
        return _remote(server, token, "/api/export/figure", {
            "campaign": campaign, "kind": kind, "metric": metric, "format": fmt, "width": size.width,
            "height": size.height_mm, "dpi": size.dpi, **look})
    from wmrlab.db.repositories.campaigns import CampaignStore
    from wmrlab.db.selection import campaign_records

    record, read_rows = campaign_records(database, campaign)
    return export_campaign_figure(record, read_rows, lambda limit: CampaignStore(database).sample_rows(record, limit),
                                  kinds=kind, metric=metric, look=CampaignLook(**look), fmt=fmt, size=size)


@app.command("mjcf")
def mjcf_command(
    robot: str = typer.Option(..., "--robot", help="A robot preset (wmrlab robots lists them)."),
    friction: float = typer.Option(1.0, "--friction", help="Wheel–ground sliding friction."),
    timestep: float = typer.Option(0.001, "--timestep", help="MuJoCo's step [s]."),
    output: Path | None = OUTPUT,
) -> None:
    """The MJCF model wmrlab generates for a robot preset (what [plant] engine = "mujoco" runs by default):
    chassis, wheels with the preset's wheel inertia and friction, caster, ground, torque motors."""
    from wmrlab.core.engines.mjcf import generated_model
    from wmrlab.core.engines.spec import PlantEngine
    from wmrlab.scenario import robots

    if robot not in robots.names():
        raise SpecError("--robot", robot, f"allowed: {', '.join(robots.names())}")
    PlantEngine(timestep=timestep, friction=friction)  # the same bounds as a scenario's
    text = generated_model(robots.get(robot).robot, friction, timestep, name=robot)
    if output is None:
        sys.stdout.write(text)
    else:
        write_output(output, text)


from wmrlab.cli.export_controller import controller_command  # noqa: E402 - its own module, registered here

app.command("controller")(controller_command)
