"""/api/benchmarks: list the benchmarks, offer a form its choices and a spec's cost, submit a fair benchmark,
read its progress, report and findings in words, download its tables, and simulate a leaderboard cell's best
gains as a run for the compare view. A benchmark runs as a `benchmark` job: follow
it with /api/jobs/{job_id}/events (a `progress` event per finished cell)."""

from __future__ import annotations

from typing import Annotated, Literal

from fastapi import APIRouter, Body, Header, HTTPException, Path, Query, Response

from wmrlab.api.admission import ClientDep
from wmrlab.api.deps import ServicesDep
from wmrlab.api.record_state import TABLE_CONTENT, answer_submitted, job_state
from wmrlab.api.schemas.benchmarks import (BenchmarkBrief, BenchmarkChoices, BenchmarkCreate, BenchmarkEstimate,
                                           BenchmarkPage, BenchmarkPublic, BenchmarkSubmitted, BestRunCreate)
from wmrlab.api.schemas.common import ERRORS
from wmrlab.api.schemas.jobs import JobPublic
from wmrlab.db.errors import ConflictError
from wmrlab.db.repositories.benchmarks import BenchmarkRecord, BenchmarkStore
from wmrlab.jobs.benchmark_results import stored_report
from wmrlab.jobs.benchmark_submission import benchmark_payload, benchmark_spec, submit_benchmark
from wmrlab.db.job_states import JobKind
from wmrlab.jobs.submission import Labels, request_hash, simulate_payload, submit
from wmrlab.reports.render import MEDIA_TYPES, SUFFIXES
from wmrlab.scenario import ScenarioSpec, SpecValidationError

router = APIRouter(prefix="/api/benchmarks", tags=["benchmarks"])

BenchmarkId = Annotated[int, Path(ge=1, le=2**62)]


def _store(services) -> BenchmarkStore:
    return BenchmarkStore(services.db)


def _status(services, record: BenchmarkRecord) -> tuple[str, str | None]:
    return job_state(services, record.job_id, record.status)


@router.get("", response_model=BenchmarkPage, responses={422: ERRORS[422]})
def list_benchmarks(services: ServicesDep, limit: Annotated[int, Query(ge=1, le=200)] = 20,
                    offset: Annotated[int, Query(ge=0, le=10**9)] = 0) -> BenchmarkPage:
    """Newest first, each with its state and shape."""
    records, total = _store(services).list(limit=limit, offset=offset)
    items = []
    for record in records:
        status, _ = _status(services, record)
        spec = record.spec
        items.append(BenchmarkBrief(
            id=record.id, job_id=record.job_id, name=record.name, status=status, done=record.done,
            total=record.total, controllers=spec["controllers"], scenarios=spec["scenarios"],
            optimizers=[o["type"] for o in spec["optimizers"]], seeds=spec["seeds"], budget=spec["budget"],
            created_at=record.created_at, finished_at=record.finished_at))
    return BenchmarkPage(items=items, total=total, limit=limit, offset=offset)


@router.get("/choices", response_model=BenchmarkChoices)
def benchmark_choices() -> BenchmarkChoices:
    """The controllers (the form checks the thesis's three at first), the suites' scenarios (default,
    machine), the shipped scenario presets (as preset:NAME) and the optimizers a benchmark spec may name."""
    from wmrlab.benchmark.controllers import registered_controllers
    from wmrlab.benchmark.scenario_sources import SUITES
    from wmrlab.benchmark.tables import controller_label
    from wmrlab.core import controllers
    from wmrlab.scenario.presets import PRESET_PREFIX, presets
    from wmrlab.tuning.optimizer_spec import OPTIMIZERS

    return BenchmarkChoices(
        controllers=[{"name": c, "label": controller_label(c)} for c in registered_controllers()],
        default_controllers=[c.name for c in controllers.thesis()],
        suites={name: list(names()) for name, names in SUITES.items()},
        presets=[{"name": PRESET_PREFIX + p.name, "title": p.title} for p in presets("scenario")],
        optimizers=list(OPTIMIZERS))


@router.post("/estimate", response_model=BenchmarkEstimate, responses={413: ERRORS[413], 422: ERRORS[422]})
def estimate_benchmark(services: ServicesDep, body: Annotated[BenchmarkCreate, Body()]) -> BenchmarkEstimate:
    """What the spec will cost: tunings, simulations, simulated steps and the CPU seconds estimated from a
    batch of each scenario and a short tuning of each optimizer timed here; refused as a submission would be."""
    from wmrlab.benchmark.cost import benchmark_cost
    from wmrlab.benchmark.pool import default_workers

    settings = services.settings
    spec = benchmark_spec(body.spec, settings.max_tuning_work, settings.max_benchmark_work)
    cost = benchmark_cost(spec, measure=True)
    return BenchmarkEstimate(**cost, cores=default_workers(), max_steps=settings.max_benchmark_work)


@router.post("", status_code=202, response_model=BenchmarkSubmitted,
             responses={k: ERRORS[k] for k in (409, 413, 422)})
def create_benchmark(
    services: ServicesDep,
    response: Response,
    body: Annotated[BenchmarkCreate, Body()],
    client: ClientDep,
    idempotency_key: Annotated[str | None, Header(min_length=1, max_length=200)] = None,
) -> BenchmarkSubmitted:
    """Queue a benchmark job; its benchmark exists at once (`benchmark_id`), its cells as they finish."""
    spec = benchmark_spec(body.spec, services.settings.max_tuning_work, services.settings.max_benchmark_work)
    payload = benchmark_payload(spec, Labels(name=body.name, tags=body.tags, notes=body.notes))
    job, benchmark_id, created = submit_benchmark(
        services.jobs, services.runs, _store(services), spec, payload, max_attempts=services.settings.max_attempts,
        idempotency_key=idempotency_key,
        body_hash=request_hash(body.model_dump(mode="json")) if idempotency_key else None, client=client)
    answer_submitted(services, response, created, f"/api/benchmarks/{benchmark_id}")
    return BenchmarkSubmitted(benchmark_id=benchmark_id, job=JobPublic.of(job))


@router.get("/{benchmark_id}", response_model=BenchmarkPublic, responses={404: ERRORS[404], 422: ERRORS[422]})
def get_benchmark(services: ServicesDep, benchmark_id: BenchmarkId) -> BenchmarkPublic:
    """The benchmark's spec, state and the report of its finished cells."""
    from wmrlab.benchmark.findings import benchmark_findings

    store = _store(services)
    record = store.get(benchmark_id)
    status, error = _status(services, record)
    report = stored_report(store, record)
    if report is not None and "findings" not in report:  # stored before the findings were reported
        report = {**report, "findings": benchmark_findings(report)}
    return BenchmarkPublic(id=record.id, job_id=record.job_id, name=record.name, status=status, error=error,
                           done=record.done, total=record.total, spec=record.spec, elapsed=record.elapsed,
                           report=report, created_at=record.created_at,
                           finished_at=record.finished_at)


@router.get("/{benchmark_id}/export", responses={**TABLE_CONTENT, 404: ERRORS[404], 409: ERRORS[409],
                                                 422: ERRORS[422]})
def export_benchmark(services: ServicesDep, benchmark_id: BenchmarkId,
                     table: Literal["leaderboard", "optimizers", "controllers", "all"] = "leaderboard",
                     format: Literal["csv", "markdown", "latex", "json"] = "csv",
                     precision: Annotated[int, Query(ge=0, le=12)] = 4) -> Response:
    """The leaderboard or the test tables, the bytes of `wmrlab benchmark --table … --format …`."""
    from wmrlab.benchmark.tables import render_benchmark

    store = _store(services)
    record = store.get(benchmark_id)
    report = stored_report(store, record)
    if report is None:
        raise ConflictError(f"benchmark {benchmark_id} has no finished cell yet")
    filename = f"benchmark-{benchmark_id}-{table}{SUFFIXES[format]}"
    return Response(render_benchmark(report, table, format, precision), media_type=MEDIA_TYPES[format],
                    headers={"Content-Disposition": f'attachment; filename="{filename}"'})


@router.get("/{benchmark_id}/figures/{kind}", responses={404: ERRORS[404], 409: ERRORS[409], 422: ERRORS[422],
                                                         200: {"content": {"application/json": {}}}})
def benchmark_figure(services: ServicesDep, benchmark_id: BenchmarkId, kind: Literal["anytime", "ranks"],
                     controller: Annotated[str | None, Query(max_length=64)] = None,
                     scenario: Annotated[str | None, Query(max_length=100)] = None) -> Response:
    """A figure of the report (`reports.figures.benchmark`): `anytime`, one controller's curves on one scenario
    (default: the spec's last controller, first scenario), or `ranks`, the optimizers' mean ranks."""
    from pydantic_core import to_json

    from wmrlab.benchmark.tables import OPTIMIZER_LABELS
    from wmrlab.reports.figures.benchmark import anytime_figure, ranks_figure

    store = _store(services)
    record = store.get(benchmark_id)
    report = stored_report(store, record)
    if report is None:
        raise ConflictError(f"benchmark {benchmark_id} has no finished cell yet")
    if kind == "ranks":
        figure = ranks_figure(report["optimizer_tests"], OPTIMIZER_LABELS)
    else:
        spec = record.spec
        controller = controller or spec["controllers"][-1]
        scenario = scenario or spec["scenarios"][0]
        for field, value, allowed in (("controller", controller, spec["controllers"]),
                                      ("scenario", scenario, spec["scenarios"])):
            if value not in allowed:
                raise SpecValidationError([{"field": field, "value": value,
                                            "message": f"one of the benchmark's {field}s: {', '.join(allowed)}"}])
        curves = [c for c in report["anytime"] if (c["controller"], c["scenario"]) == (controller, scenario)]
        figure = anytime_figure(curves, controller, scenario, spec["objective"], OPTIMIZER_LABELS)
    return Response(to_json(figure, inf_nan_mode="null"), media_type="application/json")


@router.post("/{benchmark_id}/best-run", status_code=202, response_model=JobPublic,
             responses={404: ERRORS[404], 422: ERRORS[422]})
def best_run(services: ServicesDep, response: Response, benchmark_id: BenchmarkId, client: ClientDep,
             body: Annotated[BestRunCreate, Body()]) -> JobPublic:
    """Simulate the best seed's gains of one (controller, scenario, optimizer) cell on its scenario as a
    stored run with its full series; a run stored already is returned at once."""
    from wmrlab.benchmark import BenchmarkSpec

    store = _store(services)
    record = store.get(benchmark_id)
    report = stored_report(store, record) or {"summaries": []}
    summary = next((s for s in report["summaries"] if (s["controller"], s["scenario"], s["optimizer"]) ==
                    (body.controller, body.scenario, body.optimizer)), None)
    if summary is None:
        raise HTTPException(404, detail=[{"field": "body", "value": body.model_dump(),
                                          "message": f"benchmark {benchmark_id} has no finished cell like this"}])
    name = f"{summary['controller']} tuned by {summary['optimizer']} (seed {summary['best_seed']})"
    scenario = BenchmarkSpec.parse(record.spec).scenario_document(body.scenario)
    title = scenario.get("name") or body.scenario
    spec = ScenarioSpec.parse({**scenario, "name": f"{title}: {name}", "controller": body.controller,
                               "gains": summary["best_gains"]})
    payload = simulate_payload([spec], Labels(tags=["benchmark", f"benchmark-{benchmark_id}"]))
    job, created = submit(services.jobs, services.runs, JobKind.SIMULATE, payload,
                          max_attempts=services.settings.max_attempts, client=client)
    if created:
        services.job_queued()
    response.headers["Location"] = f"/api/jobs/{job.id}"
    return JobPublic.of(job)
