"""/api/tunings: a GA tuning with its per-generation history."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Path, Query

from wmrlab.api.deps import ServicesDep
from wmrlab.api.schemas.common import ERRORS
from wmrlab.api.schemas.tunings import TuningPublic

router = APIRouter(prefix="/api/tunings", tags=["tunings"])


@router.get("", response_model=list[TuningPublic])
def list_tunings(services: ServicesDep, limit: Annotated[int, Query(ge=1, le=200)] = 20,
                 offset: Annotated[int, Query(ge=0, le=10**9)] = 0) -> list[TuningPublic]:
    return [TuningPublic.of(t) for t in services.tunings.list(limit=limit, offset=offset)]


@router.get("/{tuning_id}", response_model=TuningPublic, responses={404: ERRORS[404]})
def get_tuning(services: ServicesDep, tuning_id: Annotated[int, Path(ge=1, le=2**62)]) -> TuningPublic:
    return TuningPublic.of(services.tunings.get(tuning_id))
