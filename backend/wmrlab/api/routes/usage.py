"""/api/usage: the storage the asking client's runs use, against its quota."""

from __future__ import annotations

from fastapi import APIRouter, Request
from pydantic import BaseModel

from wmrlab.api.admission import client_of
from wmrlab.api.deps import ServicesDep
from wmrlab.db.repositories.usage import UsageStore

router = APIRouter(prefix="/api", tags=["service"])


class UsagePublic(BaseModel):
    client: str
    runs: int
    series_bytes: int
    series_quota_bytes: int


@router.get("/usage", response_model=UsagePublic)
def usage(services: ServicesDep, request: Request) -> UsagePublic:
    """The runs this client's jobs stored and the bytes of their time series; at the quota, submissions get 507."""
    used = UsageStore(services.db).of(client_of(request))
    return UsagePublic(client=used.client, runs=used.runs, series_bytes=used.series_bytes,
                       series_quota_bytes=services.settings.series_quota_bytes)
