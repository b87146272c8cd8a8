"""/api/thesis/export: the reproduction's tables (GET /api/thesis's rows and headlines) as a download."""

from __future__ import annotations

from typing import Annotated, Literal

from fastapi import APIRouter, Query, Response

from wmrlab.api.deps import ServicesDep
from wmrlab.api.record_state import TABLE_CONTENT
from wmrlab.api.schemas.common import ERRORS

router = APIRouter(prefix="/api/thesis", tags=["service"])


@router.get("/export", responses={**TABLE_CONTENT, 422: ERRORS[422]})
def export_thesis(services: ServicesDep, format: Literal["csv", "markdown", "latex", "json"] = "csv",
                  precision: Annotated[int, Query(ge=0, le=12)] = 4) -> Response:
    """The tables of `wmrlab reproduce --format markdown|latex` in any table format (computed once per server)."""
    from wmrlab.thesis import reproduce
    from wmrlab.thesis.downloads import reproduction_download

    export = reproduction_download(services.cached("thesis-reproduction", reproduce), format, precision)
    return Response(export.content, media_type=export.media_type,
                    headers={"Content-Disposition": f'attachment; filename="{export.filename}"'})
