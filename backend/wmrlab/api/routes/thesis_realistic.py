"""/api/thesis/realistic: Tables 5.10–5.15 on the thesis robot with its DC motors at a stated controller rate,
with the thesis's gains and with gains tuned for the machine (`wmrlab.thesis.realistic`), and its tables as
downloads; and the same runs with MuJoCo as the plant (`wmrlab.thesis.realistic_engine`). Computed once per
rate in a background process; until then the answer is 202 "computing"."""

from __future__ import annotations

from typing import Annotated, Literal

from fastapi import APIRouter, Query, Response
from fastapi.responses import JSONResponse
from pydantic import BaseModel, Field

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


class EngineColumnPublic(BaseModel):
    """`computing` (HTTP 202) until the comparison and then its runs in MuJoCo are done, then `ready`."""

    status: Literal["computing", "ready"]
    rate: float = Field(description="The controller's rate [Hz]")
    robots: dict[str, str] = Field(default_factory=dict, description="The column's robots and their labels")
    cells: list[dict] = Field(default_factory=list, description="Per table, controller, gains and robot: "
                              "rms_epose [m], diverged_at [s], final_epose [m], tracks, status")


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


@router.get("/mujoco", response_model=EngineColumnPublic, status_code=200,
            responses={202: {"model": EngineColumnPublic, "description": "Still computing; ask again"},
                       422: ERRORS[422], **_FAILED})
def realistic_in_mujoco(services: ServicesDep, response: Response, rate: Rate = DEFAULT_RATE):
    """The comparison's runs with MuJoCo as the plant, on the thesis robot with its motors and on the TurtleBot3
    Burger as built, with the thesis's and the tuned gains (computed once the comparison is)."""
    from wmrlab.core.engines import engine_module
    from wmrlab.thesis.realistic_engine import ENGINE_ROBOTS, mujoco_columns

    rate = _rate(rate)
    engine_module("mujoco")  # a SpecError naming the extra when MuJoCo is not installed
    outcome = _outcome(services, rate)
    if outcome.state == "ready":
        background = services.cached("background", BackgroundResults)
        outcome = background.get(("thesis-realistic-mujoco", rate), mujoco_columns, rate, outcome.value.tuned_gains)
    if outcome.state == "failed":
        return _failed(rate, outcome.error)
    if outcome.state == "computing":
        response.status_code = 202
        return EngineColumnPublic(status="computing", rate=rate)
    return EngineColumnPublic(status="ready", rate=rate, robots=ENGINE_ROBOTS,
                              cells=[cell.as_dict() for cell in outcome.value])
