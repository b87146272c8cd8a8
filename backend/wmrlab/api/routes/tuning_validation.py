"""POST /api/tunings/{id}/validate: re-simulate a stored tuning's best distinct gain sets in MuJoCo, as a
`validate` job; its outcome lands in the tuning's `result.validation` (`wmrlab.tuning.validation`)."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Body, Path, Response
from pydantic import BaseModel, ConfigDict, Field

from wmrlab.api.admission import ClientDep
from wmrlab.api.deps import ServicesDep
from wmrlab.api.record_state import answer_submitted
from wmrlab.api.schemas.common import ERRORS
from wmrlab.api.schemas.jobs import JobPublic
from wmrlab.db.job_states import JobKind
from wmrlab.jobs.submission import submit
from wmrlab.scenario import SpecValidationError
from wmrlab.tuning.validate_spec import MAX_VALIDATED, ValidateSpec

router = APIRouter(prefix="/api/tunings", tags=["tunings"])


class ValidateRequest(BaseModel):
    """How many of the best distinct gain sets (default: the spec's `[validate]` top, else 10)."""

    model_config = ConfigDict(extra="forbid", strict=True)

    top: int | None = Field(None, ge=2, le=MAX_VALIDATED)


@router.post("/{tuning_id}/validate", status_code=202, response_model=JobPublic,
             responses={k: ERRORS[k] for k in (404, 422)})
def validate_tuning(services: ServicesDep, response: Response, client: ClientDep,
                    tuning_id: Annotated[int, Path(ge=1, le=2**62)],
                    body: Annotated[ValidateRequest | None, Body()] = None) -> JobPublic:
    """Queue a `validate` job of the tuning; follow it with /api/jobs/{job_id}/events."""
    from wmrlab.core.engines import engine_module

    record = services.tunings.get(tuning_id)  # 404 when not stored
    if not record.history:
        raise SpecValidationError([{"field": "tuning", "value": tuning_id,
                                    "message": "this tuning has no generations yet to validate"}])
    engine_module("mujoco")  # a SpecError naming the extra when MuJoCo is not installed
    spec = ValidateSpec.model_validate(record.spec.get("validate") or {})
    if body is not None and body.top is not None:
        spec = ValidateSpec(engine=spec.engine, top=body.top)
    job, created = submit(services.jobs, services.runs, JobKind.VALIDATE,
                          {"tuning_id": tuning_id, "validate": spec.model_dump(mode="json")},
                          max_attempts=services.settings.max_attempts, client=client)
    answer_submitted(services, response, created, f"/api/tunings/{tuning_id}")
    return JobPublic.of(job)
