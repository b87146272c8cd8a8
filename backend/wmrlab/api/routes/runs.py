"""/api/runs: stored runs — list (filter, sort by any metric, paginate), detail, time series, edit, delete."""

from __future__ import annotations

from typing import Annotated, Literal

import numpy as np
from fastapi import APIRouter, Path, Query, Response
from pydantic_core import to_json

from wmrlab.api.deps import ServicesDep
from wmrlab.api.series_stream import DERIVED, full_series, wanted_channels
from wmrlab.reports.figures.downsample import minmax_indices
from wmrlab.api.routes import exports
from wmrlab.api.schemas.common import ERRORS
from wmrlab.api.routes.compare import parse_ids
from wmrlab.api.schemas.run_ranges import MAX_RANGES, RANGE_HELP, parse_ranges
from wmrlab.api.schemas.runs import RunPage, RunPublic, RunSummary, RunUpdate
from wmrlab.api.schemas.verdict_lines import RunVerdicts, VerdictLine
from wmrlab.core import trajectories
from wmrlab.core.engines.spec import ENGINE_CHANNELS
from wmrlab.core.realistic_kernel import EXTRA_CHANNELS
from wmrlab.core.simulate import CHANNELS
from wmrlab.db.repositories import SORTABLE, RunFilter
from wmrlab.db.repositories.deletions import MAX_BULK_RUNS
from wmrlab.db.selection import run_blocks
from wmrlab.reports.stored_series import StoredRunSeries, stored_run_series
from wmrlab.scenario.controller_name import ControllerName
from wmrlab.scenario.verdicts import reference_top_speed, run_verdicts

router = APIRouter(prefix="/api/runs", tags=["runs"])

RunId = Annotated[int, Path(ge=1, le=2**62)]
SortKey = Literal[tuple(SORTABLE) + tuple(f"-{s}" for s in SORTABLE)]  # type: ignore[valid-type]
Hash = Annotated[str, Query(min_length=64, max_length=64, pattern="^[0-9a-f]{64}$")]
SERVED_CHANNELS = [c for c in CHANNELS if c != "t"] + list(DERIVED)
# a run with the realism layers also has currents, voltages, measured velocities and held torque commands
REALISM_CHANNELS = SERVED_CHANNELS + list(EXTRA_CHANNELS)


def served_channels(run) -> list[str]:
    engine = ((run.scenario or {}).get("plant") or {}).get("engine")
    if engine in ENGINE_CHANNELS:  # a run in another engine records the realistic loop's and its own channels
        return REALISM_CHANNELS + list(ENGINE_CHANNELS[engine])
    return REALISM_CHANNELS if run.metrics.get("peak_current") is not None else SERVED_CHANNELS


@router.get("", response_model=RunPage, responses={422: ERRORS[422]})
def list_runs(
    services: ServicesDep,
    controller: ControllerName | None = None,
    trajectory: Literal[trajectories.names()] | None = None,  # type: ignore[valid-type]
    tag: Annotated[str | None, Query(min_length=1, max_length=64)] = None,
    job: Annotated[int | None, Query(ge=1, le=2**62)] = None,
    tuning: Annotated[int | None, Query(ge=1, le=2**62)] = None,
    scenario_hash: Hash = None,
    content_hash: Hash = None,
    q: Annotated[str | None, Query(max_length=200, description="Words found in the name, a tag or the notes")] = None,
    ranges: Annotated[list[str] | None, Query(alias="range", max_length=MAX_RANGES, description=RANGE_HELP)] = None,
    ids: Annotated[str | None, Query(max_length=MAX_BULK_RUNS * 20, description="Only these run ids")] = None,
    sort: Annotated[SortKey, Query(description="A metric or column; '-' first for descending")] = "-id",
    limit: Annotated[int, Query(ge=1, le=500)] = 50,
    offset: Annotated[int, Query(ge=0, le=10**9)] = 0,
) -> RunPage:
    where = RunFilter(controller=controller, trajectory=trajectory, tag=tag, job_id=job, tuning_id=tuning,
                      scenario_hash=scenario_hash, content_hash=content_hash, text=q, ranges=parse_ranges(ranges),
                      ids=parse_ids(ids, "ids", most=MAX_BULK_RUNS) if ids is not None else None)
    items, total = services.runs.list(where, sort=sort, limit=limit, offset=offset, full=True)
    return RunPage(items=[RunSummary.of(r) for r in items], total=total, limit=limit, offset=offset, sort=sort)


@router.get("/{run_id}", response_model=RunPublic, responses={404: ERRORS[404]})
def get_run(services: ServicesDep, run_id: RunId) -> RunPublic:
    run = services.runs.get(run_id)
    return RunPublic.of(run, served_channels(run))


@router.get("/{run_id}/verdicts", response_model=RunVerdicts, responses={404: ERRORS[404]})
def get_verdicts(services: ServicesDep, run_id: RunId) -> RunVerdicts:
    """Why the run failed, in words, as `wmrlab simulate` prints it (wmrlab.scenario.verdicts)."""
    run = services.runs.get(run_id)
    names, data = services.runs.series(run_id)
    speed = (reference_top_speed(*(data[:, names.index(c)] for c in ("t", "x_r", "y_r")))
             if {"t", "x_r", "y_r"} <= set(names) else None)
    found = run_verdicts(run.scenario or {}, run.metrics, run.diverged, run.diverged_at, speed)
    return RunVerdicts(run_id=run.id, verdicts=[VerdictLine(kind=v.kind, text=v.text) for v in found])


@router.get("/{run_id}/timeseries", responses={404: ERRORS[404], 422: ERRORS[422],
                                                200: {"content": {"application/json": {}}}})
def get_timeseries(
    services: ServicesDep,
    run_id: RunId,
    channels: Annotated[str | None, Query(max_length=1000, description="Comma-separated; default all")] = None,
    max_points: Annotated[int, Query(ge=10, le=1_000_000)] = 2000,
    full: Annotated[bool, Query(description="Every sample, no downsampling")] = False,
    format: Annotated[Literal["csv", "json", "mat"] | None,
                      Query(description="A full-resolution download in this format")] = None,
    precision: Annotated[int | None, Query(ge=0, le=12, description="Decimals of a download")] = None,
) -> Response:
    """`{"t": [...], "<channel>": [...], ...}` on one time grid, downsampled (per-bucket min and max of every
    channel kept) to at most `max_points` samples unless `full` (every sample, streamed); with `format`, every
    sample as a download."""
    if format is not None:
        return exports.timeseries_download(services, run_id, fmt=format, channels=channels, precision=precision)
    if full:  # streamed: a long run is never whole in memory
        stored = stored_run_series(*run_blocks(services.db, run_id))
        available = [n for n in stored.stored.channels if n != "t"] + list(DERIVED)
        wanted = wanted_channels(channels, available)
        return full_series(StoredRunSeries(stored.stored, ["t", *wanted], stored.run, stored.scenario))
    run = services.runs.get(run_id)
    names, data = services.runs.series(run_id)
    wanted = wanted_channels(channels, [n for n in names if n != "t"] + list(DERIVED))
    columns = np.column_stack([_channel(c, names, data, run.scenario) for c in wanted])
    rows = minmax_indices(columns, max_points)
    out = {"t": data[rows, names.index("t")].tolist()}
    for i, name in enumerate(wanted):
        out[name] = columns[rows, i].tolist()
    return Response(to_json(out, inf_nan_mode="null"), media_type="application/json")


def _channel(name: str, names: list[str], data: np.ndarray, scenario: dict) -> np.ndarray:
    if name == "e_pose":
        return np.hypot(data[:, names.index("e_x")], data[:, names.index("e_y")])
    if name == "tau_d":  # τ_d = amplitude · sin(frequency · t)
        d = scenario["disturbance"]
        return d["amplitude"] * np.sin(d["frequency"] * data[:, names.index("t")])
    return data[:, names.index(name)]


@router.patch("/{run_id}", response_model=RunPublic, responses={404: ERRORS[404], 422: ERRORS[422]})
def update_run(services: ServicesDep, run_id: RunId, body: RunUpdate) -> RunPublic:
    run = services.runs.update(run_id, name=body.name, notes=body.notes, tags=body.tags,
                               fields=set(body.model_fields_set))
    return RunPublic.of(run, served_channels(run))


@router.delete("/{run_id}", status_code=204, responses={404: ERRORS[404]})
def delete_run(services: ServicesDep, run_id: RunId) -> Response:
    services.runs.delete(run_id)
    return Response(status_code=204)
