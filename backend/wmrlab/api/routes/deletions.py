"""Deleting runs (many at once), jobs, tunings and campaigns — admin scope, as every DELETE — each in one
transaction, with GET …/deletion saying beforehand what it removes and keeps (wmrlab.db.repositories.deletions).
"""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Path, Query

from wmrlab.api.deps import ServicesDep
from wmrlab.api.routes.compare import parse_ids
from wmrlab.api.schemas.common import ERRORS
from wmrlab.api.schemas.deletions import DeletionPublic
from wmrlab.db.repositories.deletions import MAX_BULK_RUNS, DeletionStore

router = APIRouter(tags=["deletions"])

Id = Annotated[int, Path(ge=1, le=2**62)]
RunIds = Annotated[str, Query(max_length=MAX_BULK_RUNS * 20, description="Run ids, e.g. 3,5,8")]
WithRuns = Annotated[bool, Query(description="Delete its runs too (by default they are kept)")]
ANSWERS = {k: ERRORS[k] for k in (404, 409, 422)}


def _store(services) -> DeletionStore:
    return DeletionStore(services.db)


@router.get("/api/runs/deletion", response_model=DeletionPublic, responses=ANSWERS)
def runs_deletion(services: ServicesDep, ids: RunIds) -> DeletionPublic:
    """What DELETE /api/runs?ids=… would remove and keep."""
    return DeletionPublic.of(_store(services).plan_runs(parse_ids(ids, "ids", most=MAX_BULK_RUNS)))


@router.delete("/api/runs", response_model=DeletionPublic, responses=ANSWERS)
def delete_runs(services: ServicesDep, ids: RunIds) -> DeletionPublic:
    """Delete every run named, with its time series, or none (404 names the first id not stored)."""
    return DeletionPublic.of(_store(services).delete_runs(parse_ids(ids, "ids", most=MAX_BULK_RUNS)))


@router.get("/api/jobs/{job_id}/deletion", response_model=DeletionPublic, responses=ANSWERS)
def job_deletion(services: ServicesDep, job_id: Id, with_runs: WithRuns = False) -> DeletionPublic:
    return DeletionPublic.of(_store(services).plan_job(job_id, with_runs))


@router.delete("/api/jobs/{job_id}", response_model=DeletionPublic, responses=ANSWERS)
def delete_job(services: ServicesDep, job_id: Id, with_runs: WithRuns = False) -> DeletionPublic:
    """A finished job, its events and the tuning, campaign or benchmark it produced (409 while it is queued or
    running: cancel it first); its runs are kept unless `with_runs`."""
    return DeletionPublic.of(_store(services).delete_job(job_id, with_runs))


@router.get("/api/tunings/{tuning_id}/deletion", response_model=DeletionPublic, responses=ANSWERS)
def tuning_deletion(services: ServicesDep, tuning_id: Id, with_runs: WithRuns = False) -> DeletionPublic:
    return DeletionPublic.of(_store(services).plan_tuning(tuning_id, with_runs))


@router.delete("/api/tunings/{tuning_id}", response_model=DeletionPublic, responses=ANSWERS)
def delete_tuning(services: ServicesDep, tuning_id: Id, with_runs: WithRuns = False) -> DeletionPublic:
    """The tuning and its history; its job and the campaigns that used it stay; its runs unless `with_runs`."""
    return DeletionPublic.of(_store(services).delete_tuning(tuning_id, with_runs))


@router.get("/api/campaigns/{campaign_id}/deletion", response_model=DeletionPublic, responses=ANSWERS)
def campaign_deletion(services: ServicesDep, campaign_id: Id, with_runs: WithRuns = False) -> DeletionPublic:
    return DeletionPublic.of(_store(services).plan_campaign(campaign_id, with_runs))


@router.delete("/api/campaigns/{campaign_id}", response_model=DeletionPublic, responses=ANSWERS)
def delete_campaign(services: ServicesDep, campaign_id: Id, with_runs: WithRuns = False) -> DeletionPublic:
    """The campaign, its samples and its job (409 while it runs); its runs unless `with_runs`."""
    return DeletionPublic.of(_store(services).delete_campaign(campaign_id, with_runs))
