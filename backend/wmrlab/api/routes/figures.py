"""/api/figures: the figures of stored runs, tunings and campaigns as Plotly figure dicts — what the dashboard
draws, and what `GET /api/export/figure` and `wmrlab export figure` render to SVG, PDF and PNG — with the one
style (`/style`), the empty convergence figure (`/convergence`) a running tuning's page fills live, and the
empty Pareto figure (`/pareto`) a page fills with the fronts it holds."""

from __future__ import annotations

from typing import Annotated, Literal

from fastapi import APIRouter, Path, Query, Response
from pydantic_core import to_json

from wmrlab.api.deps import ServicesDep
from wmrlab.api.routes.compare import parse_ids
from wmrlab.api.routes.exports import Grouping
from wmrlab.api.campaign_figures import campaign_figures_of
from wmrlab.api.schemas.common import ERRORS
from wmrlab.core.metrics import METRIC_NAMES, REALISM_METRIC_NAMES
from wmrlab.reports.figures.campaign_catalog import CAMPAIGN_KINDS, CampaignLook
from wmrlab.reports.figures.catalog import RUN_KINDS, run_figures, tuning_figure, tuning_pareto_figure
from wmrlab.reports.figures.convergence import convergence_figure
from wmrlab.reports.figures.pareto_fronts import ParetoFront, pareto_figure
from wmrlab.reports.figures.style import BOTTOM_LEGEND, axis, base_layout
from wmrlab.reports.figures.window import TimeWindow
from wmrlab.db.selection import stored_runs, tuning_for
from wmrlab.records.selection import RunSelection

router = APIRouter(prefix="/api/figures", tags=["figures"])
Metric = Literal[METRIC_NAMES + REALISM_METRIC_NAMES]  # type: ignore[valid-type]

Time = Annotated[float | None, Query(ge=0, le=1e9, description="Time window [s]")]


@router.get("", responses={404: ERRORS[404], 422: ERRORS[422], 200: {"content": {"application/json": {}}}})
def figures(
    services: ServicesDep,
    runs: Annotated[str, Query(max_length=2000, description="Run ids, e.g. 1,2,3")],
    kinds: Annotated[str, Query(max_length=200, description=f"{', '.join(RUN_KINDS)} or all")] = "all",
    t0: Time = None, t1: Time = None,
    max_points: Annotated[int, Query(ge=10, le=100_000, description="Samples per trace")] = 3000,
    group: Grouping = None,
) -> Response:
    """`{"figures": {kind: {"data": [...], "layout": {...}}}}` for the runs, in the order given."""
    selection = RunSelection(runs=tuple(parse_ids(runs)))
    built = run_figures(stored_runs(services.db, selection), kinds.split(","), TimeWindow(t0, t1), max_points,
                        group=group)
    return Response(to_json({"figures": built}, inf_nan_mode="null"), media_type="application/json")


@router.get("/tunings/{tuning_id}", responses={404: ERRORS[404], 200: {"content": {"application/json": {}}}})
def convergence(services: ServicesDep, tuning_id: Annotated[int, Path(ge=1, le=2**62)],
                log: bool = True) -> Response:
    """A tuning's best and mean objective per generation."""
    figure = tuning_figure(tuning_for(services.db, tuning=tuning_id), log=log)
    return Response(to_json(figure, inf_nan_mode="null"), media_type="application/json")


@router.get("/tunings/{tuning_id}/pareto", responses={404: ERRORS[404], 422: ERRORS[422],
                                                    200: {"content": {"application/json": {}}}})
def pareto(services: ServicesDep, tuning_id: Annotated[int, Path(ge=1, le=2**62)]) -> Response:
    """An NSGA-II tuning's Pareto front (422 naming `kind` for a tuning without one)."""
    figure = tuning_pareto_figure(tuning_for(services.db, tuning=tuning_id))
    return Response(to_json(figure, inf_nan_mode="null"), media_type="application/json")


@router.get("/campaigns/{campaign_id}", responses={404: ERRORS[404], 409: ERRORS[409], 422: ERRORS[422],
                                                   200: {"content": {"application/json": {}}}})
def campaign(
    services: ServicesDep, campaign_id: Annotated[int, Path(ge=1, le=2**62)],
    kinds: Annotated[str, Query(max_length=200, description=f"{', '.join(CAMPAIGN_KINDS)} or all")] = "all",
    metric: Metric | None = None,
    relative: Annotated[bool, Query(description="The sweep relative to its first swept value")] = False,
    log: Annotated[bool, Query(description="The sweep's swept quantity on a log axis")] = False,
    statistic: Annotated[str, Query(max_length=8, description="The heat maps' statistic, e.g. p95")] = "mean",
    shared: Annotated[bool, Query(description="The heat maps on one colour scale")] = False,
) -> Response:
    """`{"figures": {kind: figure}, "rows": n}`: the campaign's figures (all it has by default) of `metric`
    (its spec's by default); `rows` is the number of sample rows the scatter panels draw."""
    look = CampaignLook(relative=relative, log=log, statistic=statistic, shared=shared)
    figures, rows = campaign_figures_of(services, campaign_id, kinds, metric, look)
    body = to_json({"figures": figures, "rows": rows}, inf_nan_mode="null")
    return Response(body, media_type="application/json")


@router.get("/pareto", responses={422: ERRORS[422], 200: {"content": {"application/json": {}}}})
def pareto_template(
    objective: Annotated[str, Query(pattern=r"^[a-z][a-z_]{0,31}$", description="e.g. itae")] = "itae",
    against: Annotated[str, Query(pattern=r"^[a-z][a-z_]{0,31}$", description="e.g. control_energy")] =
    "control_energy",
    title: Annotated[str | None, Query(max_length=200, description="e.g. ITAE against control energy")] = None,
) -> Response:
    """The Pareto figure with one empty front: the front's look and the layout, which a page fills with the
    fronts it holds (a benchmark's, one per controller)."""
    figure = pareto_figure([ParetoFront("", "")], objective, against, title)
    return Response(to_json(figure, inf_nan_mode="null"), media_type="application/json")


@router.get("/style")
def style() -> dict:
    """The layout every figure starts from, an axis's look and the legend under the plot (`reports.figures.style`):
    the dashboard lays its summary figures out with them, so that they look as the served ones do."""
    return {"layout": base_layout(), "axis": axis(""), "bottom_legend": BOTTOM_LEGEND}


@router.get("/convergence", responses={422: ERRORS[422], 200: {"content": {"application/json": {}}}})
def convergence_template(
    objective: Annotated[str, Query(pattern=r"^[a-z][a-z_]{0,31}$", description="e.g. itae")] = "itae",
    generations: Annotated[int | None, Query(ge=1, le=100_000, description="The run's generations")] = None,
    log: bool = True,
) -> Response:
    """The convergence figure of a tuning with no generation yet: the traces' looks and the layout, which the page
    of a running tuning fills with the generations as they arrive."""
    figure = convergence_figure([], objective, generations, log=log)
    return Response(to_json(figure, inf_nan_mode="null"), media_type="application/json")
