"""/api/campaigns: submit a robustness campaign, read its summary and samples, open a sample as a full run,
download its tables. A campaign runs as a `campaign` job: follow it with /api/jobs/{job_id}/events."""

from __future__ import annotations

from typing import Annotated, Any, Literal

from fastapi import APIRouter, Body, Header, Path, Query, Response

from wmrlab.api.admission import ClientDep
from wmrlab.api.deps import ServicesDep
from wmrlab.api.record_state import TABLE_CONTENT, answer_submitted
from wmrlab.api.schemas.campaigns import (CampaignBrief, CampaignCreate, CampaignPage, CampaignPreset,
                                          CampaignPublic, CampaignSubmitted, SamplePage, SampleRunsCreate)
from wmrlab.api.schemas.common import ERRORS
from wmrlab.api.schemas.jobs import JobPublic
from wmrlab.core.metrics import METRIC_NAMES, REALISM_METRIC_NAMES
from wmrlab.db.job_states import JobKind
from wmrlab.db.repositories.campaigns import CampaignRecord
from wmrlab.jobs.campaign_samples import sample_scenarios
from wmrlab.jobs.campaign_submission import (campaign_payload, campaign_spec, check_worst_runs_budget,
                                             submit_campaign)
from wmrlab.jobs.submission import Labels, check_series_budget, request_hash, simulate_payload, submit
from wmrlab.reports.campaign_exports import export_campaign as export_campaign_tables
from wmrlab.reports.campaign_exports import campaign_summary
from wmrlab.db.selection import campaign_arrays, campaign_records
from wmrlab.scenario import ScenarioSpec

router = APIRouter(prefix="/api/campaigns", tags=["campaigns"])

CampaignId = Annotated[int, Path(ge=1, le=2**62)]
SampleIndex = Annotated[int, Path(ge=0, le=2**31)]
Metric = Literal[METRIC_NAMES + REALISM_METRIC_NAMES]  # type: ignore[valid-type]  # realism: on the machine


def _brief(services, record: CampaignRecord) -> CampaignBrief:
    status, _ = services.campaigns.state(record)
    return CampaignBrief.of(record, status)


def _summary(services, record: CampaignRecord, metric: str | None) -> dict | None:
    """The stored summary, or (for another metric) one computed from the stored rows, once per server."""
    if record.summary is None or metric is None or metric == record.summary.get("metric"):
        return record.summary
    return services.cached(f"campaign-summary:{record.id}:{metric}",
                           lambda: campaign_summary(record, lambda: campaign_arrays(services.campaigns, record), metric))


@router.post("", status_code=202, response_model=CampaignSubmitted,
             responses={k: ERRORS[k] for k in (409, 413, 422)})
def create_campaign(
    services: ServicesDep,
    response: Response,
    body: Annotated[CampaignCreate, Body()],
    client: ClientDep,
    idempotency_key: Annotated[str | None, Header(min_length=1, max_length=200)] = None,
) -> CampaignSubmitted:
    """Queue a campaign job; its campaign exists at once (`campaign_id`), its samples once the job succeeds.
    A spec without `seed` gets one drawn here, so the stored samples can be drawn again."""
    spec = campaign_spec(body.spec, services.tunings, body.tune)
    check_worst_runs_budget(spec, services.settings.max_series_samples)
    payload = campaign_payload(spec, Labels(name=body.name, tags=body.tags, notes=body.notes), body.tune)
    job, campaign_id, created = submit_campaign(
        services.jobs, services.runs, services.campaigns, spec, payload,
        max_attempts=services.settings.max_attempts,
        idempotency_key=idempotency_key,
        body_hash=request_hash(body.model_dump(mode="json")) if idempotency_key else None, client=client)
    answer_submitted(services, response, created, f"/api/campaigns/{campaign_id}")
    return CampaignSubmitted(campaign_id=campaign_id, job=JobPublic.of(job))


@router.get("/presets", response_model=list[CampaignPreset])
def campaign_presets(services: ServicesDep) -> list[CampaignPreset]:
    """The campaign presets shipped in experiments/campaigns/, each with its spec resolved and its size."""
    return services.cached("campaign-presets", _presets)


def _presets() -> list[CampaignPreset]:
    from wmrlab.campaigns import load_campaign
    from wmrlab.paths import experiments_dir

    out = []
    for path in sorted((experiments_dir() / "campaigns").glob("*.toml")):
        spec = load_campaign(path)
        out.append(CampaignPreset(key=path.stem, name=spec.name or path.stem, description=spec.description,
                                  spec=spec.normalised(), samples=spec.sample_count, simulations=spec.evaluations,
                                  tunable=spec.tuning is not None))
    return out


@router.get("", response_model=CampaignPage, responses={422: ERRORS[422]})
def list_campaigns(services: ServicesDep, job: Annotated[int | None, Query(ge=1, le=2**62)] = None,
                   limit: Annotated[int, Query(ge=1, le=200)] = 20,
                   offset: Annotated[int, Query(ge=0, le=10**9)] = 0) -> CampaignPage:
    """Newest first; `job` gives the campaign of that job."""
    if job is not None:
        record = services.campaigns.by_job(job)
        items = [] if record is None else [_brief(services, record)]
        return CampaignPage(items=items, total=len(items), limit=limit, offset=0)
    records, total = services.campaigns.list(limit=limit, offset=offset)
    return CampaignPage(items=[_brief(services, r) for r in records], total=total, limit=limit, offset=offset)


@router.get("/{campaign_id}", response_model=CampaignPublic, responses={404: ERRORS[404], 422: ERRORS[422]})
def get_campaign(
    services: ServicesDep, campaign_id: CampaignId,
    samples: Annotated[bool, Query(description="Include the first `limit` sample rows")] = True,
    limit: Annotated[int, Query(ge=1, le=100_000)] = 1000,
    metric: Annotated[Metric | None, Query(description="Summarise this metric instead of the spec's")] = None,
) -> CampaignPublic:
    """The campaign's spec, state and summary, and (by default) its first sample rows."""
    record = services.campaigns.get(campaign_id)
    status, error = services.campaigns.state(record)
    rows = services.campaigns.sample_rows(record, limit) if samples else None
    return CampaignPublic.of(record, status, error=error, summary=_summary(services, record, metric),
                             samples=rows)


@router.get("/{campaign_id}/samples", response_model=SamplePage, responses={404: ERRORS[404]})
def list_samples(services: ServicesDep, campaign_id: CampaignId,
                 limit: Annotated[int, Query(ge=1, le=100_000)] = 1000,
                 offset: Annotated[int, Query(ge=0, le=10**9)] = 0) -> SamplePage:
    record = services.campaigns.get(campaign_id)
    return SamplePage(labels=(record.layout or {}).get("labels") or [],
                      items=services.campaigns.sample_rows(record, limit, offset),
                      total=services.campaigns.count_samples(campaign_id), limit=limit, offset=offset)


@router.get("/{campaign_id}/samples/{sample}/scenario", responses={404: ERRORS[404], 422: ERRORS[422]})
def sample_scenario_route(services: ServicesDep, campaign_id: CampaignId, sample: SampleIndex,
                          slot: Annotated[int, Query(ge=0, le=11)] = 0) -> dict[str, Any]:
    """The scenario of one sample with one controller: simulating it gives that sample's metrics exactly."""
    return sample_scenarios(services.campaigns, campaign_id, sample, [slot])[0]


@router.post("/{campaign_id}/samples/{sample}/runs", status_code=202, response_model=JobPublic,
             responses={404: ERRORS[404], 422: ERRORS[422]})
def run_sample(services: ServicesDep, response: Response, campaign_id: CampaignId, sample: SampleIndex,
               client: ClientDep, body: Annotated[SampleRunsCreate | None, Body()] = None) -> JobPublic:
    """Simulate one sample with its controllers (default all) as stored runs with full time series; runs stored
    already are returned at once."""
    scenarios = sample_scenarios(services.campaigns, campaign_id, sample, body.slots if body else None)
    specs = [ScenarioSpec.parse(s) for s in scenarios]
    check_series_budget(specs, services.settings.max_series_samples)
    payload = simulate_payload(specs, Labels(tags=["campaign", f"campaign-{campaign_id}"]))
    job, created = submit(services.jobs, services.runs, JobKind.SIMULATE, payload,
                          max_attempts=services.settings.max_attempts, client=client)
    if created:
        services.job_queued()
    response.headers["Location"] = f"/api/jobs/{job.id}"
    return JobPublic.of(job)


@router.get("/{campaign_id}/export", responses={**TABLE_CONTENT, 404: ERRORS[404], 422: ERRORS[422]})
def export_campaign(
    services: ServicesDep, campaign_id: CampaignId,
    table: Literal["summary", "band", "points", "samples"] = "summary",
    format: Literal["csv", "markdown", "latex", "json"] = "csv",
    precision: Annotated[int, Query(ge=0, le=12)] = 4,
    metric: Metric | None = None,
    statistic: Literal["mean", "std", "min", "p5", "p25", "p50", "p75", "p95", "max"] = "mean",
) -> Response:
    """A campaign's table as a download, the bytes of `wmrlab export campaign`; 409 before it has results."""
    export = export_campaign_tables(*campaign_records(services.db, campaign_id), table=table,
                                    fmt=format, precision=precision, metric=metric, statistic=statistic)
    return Response(export.content, media_type=export.media_type,
                    headers={"Content-Disposition": f'attachment; filename="{export.filename}"'})
