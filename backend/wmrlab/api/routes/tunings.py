"""/api/tunings: the stored tunings, newest first, and one GA tuning with its per-generation history."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Path, Query

from wmrlab.api.deps import ServicesDep
from wmrlab.api.schemas.common import ERRORS
from wmrlab.api.schemas.tunings import TuningBrief, TuningPage, TuningPublic

router = APIRouter(prefix="/api/tunings", tags=["tunings"])


@router.get("", response_model=TuningPage, responses={422: ERRORS[422]})
def list_tunings(services: ServicesDep, limit: Annotated[int, Query(ge=1, le=200)] = 20,
                 offset: Annotated[int, Query(ge=0, le=10**9)] = 0) -> TuningPage:
    """Newest first, without their histories (GET /api/tunings/{id} has a tuning's)."""
    items, total = services.tunings.briefs(limit=limit, offset=offset)
    return TuningPage(items=[TuningBrief.of(t) for t in items], total=total, limit=limit, offset=offset)


@router.get("/{tuning_id}", response_model=TuningPublic, responses={404: ERRORS[404]})
def get_tuning(services: ServicesDep, tuning_id: Annotated[int, Path(ge=1, le=2**62)]) -> TuningPublic:
    return TuningPublic.of(services.tunings.get(tuning_id))
