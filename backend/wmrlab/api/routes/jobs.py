"""/api/jobs: submit simulations and tunings, follow them (polling or Server-Sent Events), cancel them."""

from __future__ import annotations

import json
from typing import Annotated

from fastapi import APIRouter, Body, Header, Path, Query, Request, Response
from fastapi.concurrency import run_in_threadpool
from pydantic_core import to_json
from sse_starlette import EventSourceResponse, ServerSentEvent

from wmrlab.api.admission import ClientDep
from wmrlab.api.auth import credential_revoked
from wmrlab.api.compiling import with_compiling
from wmrlab.api.deps import ServicesDep
from wmrlab.api.record_state import answer_submitted
from wmrlab.api.schemas.common import ERRORS, JobKindName, JobStatusName
from wmrlab.api.schemas.jobs import JobCreate, JobDetail, JobPage, JobPublic, SimulateJobCreate
from wmrlab.db.job_states import FINISHED, JobKind
from wmrlab.db.records import EventRecord
from wmrlab.jobs.submission import (Labels, check_series_budget, request_hash, simulate_payload, simulation_specs,
                                    submit, tune_payload, tuned_simulation, tuning_spec)

router = APIRouter(prefix="/api/jobs", tags=["jobs"])


def server_sent_event(event: EventRecord) -> bytes:
    """A job event as the `/events` stream sends it: its id (to resume from), its name and its data."""
    data = to_json({"job_id": event.job_id, **event.data}, inf_nan_mode="null").decode()
    return ServerSentEvent(data=data, event=event.event, id=str(event.id)).encode()


JobId = Annotated[int, Path(ge=1, le=2**62)]
STREAM_CHECK_SECONDS = 1.0  # how often a quiet stream checks that its client is still there
BACKLOG_PAGE = 200  # events per read of a stream's backlog


@router.post("", status_code=202, response_model=JobPublic, responses={k: ERRORS[k] for k in (409, 413, 422)})
def create_job(
    services: ServicesDep,
    response: Response,
    # The discriminator on Body too: FastAPI before 0.157 drops the one inside JobCreate (errors would name
    # every member of the union instead of the field).
    body: Annotated[JobCreate, Body(discriminator="kind")],
    client: ClientDep,
    idempotency_key: Annotated[str | None, Header(min_length=1, max_length=200)] = None,
) -> JobPublic:
    """Queue a job. The same `Idempotency-Key` returns the same job; a simulation whose runs are stored already
    (same hash) succeeds at once with them unless `force` is set."""
    labels = Labels(name=body.name, tags=body.tags, notes=body.notes)
    if isinstance(body, SimulateJobCreate):
        kind = JobKind.SIMULATE
        controllers, gains = body.controllers, body.gains
        if body.tuning is not None:
            controllers, gains = tuned_simulation(services.tunings, body.tuning, controllers, gains)
        specs = simulation_specs(body.scenario, controllers, gains)
        check_series_budget(specs, services.settings.max_series_samples)
        payload = simulate_payload(specs, labels, body.force, body.tuning)
    else:
        kind = JobKind.TUNE
        spec = tuning_spec(body.spec, services.settings.max_tuning_work)
        check_series_budget([s for s, _ in spec.scenarios], services.settings.max_series_samples, "spec.scenario")
        payload = tune_payload(spec, labels)
    job, created = submit(services.jobs, services.runs, kind, payload,
                          max_attempts=services.settings.max_attempts, idempotency_key=idempotency_key,
                          body_hash=request_hash(body.model_dump(mode="json")) if idempotency_key else None,
                          client=client)
    answer_submitted(services, response, created, f"/api/jobs/{job.id}")
    return JobPublic.of(job)


@router.get("", response_model=JobPage, responses={422: ERRORS[422]})
def list_jobs(
    services: ServicesDep,
    status: JobStatusName | None = None,
    kind: JobKindName | None = None,
    limit: Annotated[int, Query(ge=1, le=500)] = 50,
    offset: Annotated[int, Query(ge=0, le=10**9)] = 0,
) -> JobPage:
    items, total = services.jobs.list(status=status, kind=kind, limit=limit, offset=offset)
    return JobPage(items=with_compiling(services.db, [JobPublic.of(j) for j in items]), total=total, limit=limit,
                   offset=offset)


@router.get("/{job_id}", response_model=JobDetail, responses={404: ERRORS[404]})
def get_job(services: ServicesDep, job_id: JobId) -> JobDetail:
    return with_compiling(services.db, [JobDetail.of(services.jobs.get(job_id))])[0]


@router.post("/{job_id}/cancel", status_code=202, response_model=JobPublic,
             responses={404: ERRORS[404], 409: ERRORS[409]})
def cancel_job(services: ServicesDep, job_id: JobId) -> JobPublic:
    """A queued job is cancelled at once; a running tuning stops at its next generation, a running simulation
    at once (its pool process is stopped and its slot takes the next job). 409 for a job that has finished."""
    job = services.jobs.request_cancel(job_id)
    services.cancel_requested()
    return JobPublic.of(job)


@router.get("/{job_id}/events", responses={404: ERRORS[404], 200: {"content": {"text/event-stream": {}}}})
async def job_events(
    services: ServicesDep,
    request: Request,
    job_id: JobId,
    last_event_id: Annotated[int | None, Header(ge=0, le=2**62)] = None,
    after: Annotated[int | None, Query(ge=0, le=2**62, description="Resume after this event id")] = None,
) -> EventSourceResponse:
    """Server-Sent Events read from the database: `status`, `progress`, `generation` (a GA generation's best,
    mean, worst and best gains), `compiling` and `compiled` (a loop compiled on the first run on this machine)
    and a final `end`. Each event's id resumes the stream (Last-Event-ID). Every
    open stream is fed by the service's one notifier (wmrlab.api.event_notifier)."""
    await run_in_threadpool(services.jobs.get, job_id)  # 404 before the stream starts
    start = last_event_id if last_event_id is not None else (after or 0)

    async def stream():
        notifier = services.notifier
        with notifier.subscribe(job_id, start) as subscription:
            while True:  # the backlog, read once, in pages; what follows comes from the notifier
                page = await run_in_threadpool(services.jobs.events_after, job_id, subscription.last,
                                               BACKLOG_PAGE)
                backlog = subscription.fresh(page)
                if backlog:
                    yield notifier.encoded(backlog)
                    if any(e.event == "end" for e in backlog):
                        return
                if len(page) < BACKLOG_PAGE:
                    break
            job = await run_in_threadpool(services.jobs.get, job_id)
            if job.status in FINISHED:  # finished without an `end` event of its own (older records)
                yield {"event": "end", "data": json.dumps({"job_id": job_id, "status": job.status})}
                return
            while True:
                events = await subscription.next(timeout=STREAM_CHECK_SECONDS)
                if await credential_revoked(request):  # a revoked token or session ends its streams
                    yield {"event": "revoked", "data": json.dumps({"job_id": job_id})}
                    return
                if events:
                    yield notifier.encoded(events)
                    if any(e.event == "end" for e in events):
                        return
                elif await request.is_disconnected():
                    return

    return EventSourceResponse(stream())
