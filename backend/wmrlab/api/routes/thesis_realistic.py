"""/api/thesis/realistic: Tables 5.10–5.15 on the thesis robot with its DC motors at a stated controller rate,
with the thesis's gains and with gains tuned for the machine (`wmrlab.thesis.realistic`), and its tables as
downloads. Computed once per rate in a background process; until then the answer is 202 "computing"."""

from __future__ import annotations

from typing import Annotated, Literal

from fastapi import APIRouter, Query, Response
from fastapi.responses import JSONResponse

from wmrlab.api.background import BackgroundResults
from wmrlab.api.deps import ServicesDep
from wmrlab.api.errors import error_response
from wmrlab.api.routes.exports import download
from wmrlab.api.schemas.common import ERRORS, ErrorBody
from wmrlab.api.schemas.thesis_realistic import RealisticPublic
from wmrlab.db.errors import ConflictError
from wmrlab.errors import SpecError
from wmrlab.thesis.realistic import DEFAULT_RATE, STATED_RATES, reproduce_realistic

router = APIRouter(prefix="/api/thesis/realistic", tags=["service"])

_OFFERED = ", ".join(f"{r:g}" for r in STATED_RATES)
Rate = Annotated[float, Query(description=f"The controller's rate [Hz]: one of {_OFFERED}")]
_FAILED = {500: {"model": ErrorBody, "description": "The computation failed (retried on the next request)"}}


def _rate(rate: float) -> float:
    if rate not in STATED_RATES:
        raise SpecError("rate", rate, f"allowed: {_OFFERED} (Hz)")
    return float(rate)


def _outcome(services, rate: float):
    background = services.cached("background", BackgroundResults)
    return background.get(("thesis-realistic", rate), reproduce_realistic, rate)


def _failed(rate: float, error: str) -> JSONResponse:
    return error_response(500, [{"field": "rate", "value": rate, "message": f"the computation failed: {error}"}])


@router.get("", response_model=RealisticPublic, status_code=200,
            responses={202: {"model": RealisticPublic, "description": "Still computing; ask again"},
                       422: ERRORS[422], **_FAILED})
def realistic(services: ServicesDep, response: Response, rate: Rate = DEFAULT_RATE):
    """The comparison on the machine at `rate`: every run's status, RMS errors and costs, the rankings."""
    rate = _rate(rate)
    outcome = _outcome(services, rate)
    if outcome.state == "failed":
        return _failed(rate, outcome.error)
    if outcome.state == "computing":
        response.status_code = 202
        return RealisticPublic(status="computing", rate=rate, rates=list(STATED_RATES))
    data = outcome.value.as_dict()
    return RealisticPublic(status="ready", rate=rate, rates=list(STATED_RATES), rows=data["rows"],
                           tuned_gains=data["tuned_gains"], rankings=data["rankings"],
                           printed_rankings=data["printed_rankings"], holds=data["holds"])


@router.get("/tables", responses={200: {"content": {"text/csv": {}, "text/markdown": {}, "application/x-latex": {},
                                                    "application/json": {}}},
                                  409: ERRORS[409], 422: ERRORS[422], **_FAILED})
def tables(services: ServicesDep, rate: Rate = DEFAULT_RATE,
           format: Literal["csv", "markdown", "latex", "json"] = "markdown",
           precision: Annotated[int, Query(ge=0, le=12, description="Decimals of the values")] = 4) -> Response:
    """The page's tables (one per comparison table, the rankings, the tuned gains) as a download."""
    from wmrlab.reports.exports import Export, download_name
    from wmrlab.reports.render import MEDIA_TYPES, SUFFIXES, render
    from wmrlab.thesis.realistic_tables import realistic_tables

    rate = _rate(rate)
    outcome = _outcome(services, rate)
    if outcome.state == "failed":
        return _failed(rate, outcome.error)
    if outcome.state == "computing":
        raise ConflictError(f"the comparison at {rate:g} Hz is still being computed; ask again shortly")
    text = render(realistic_tables(outcome.value), format, precision)
    return download(Export(text.encode("utf-8"), MEDIA_TYPES[format],
                           download_name(f"thesis-realistic-{rate:g}hz", SUFFIXES[format])))
