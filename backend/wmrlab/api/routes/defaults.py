"""GET /api/defaults: what each field of a scenario and of a tuning spec is when left out; the dashboard's forms
show these as their placeholders."""

from __future__ import annotations

from typing import Any

from fastapi import APIRouter
from pydantic import BaseModel, Field

from wmrlab.scenario.defaults import scenario_defaults
from wmrlab.tuning import TuningSpec

router = APIRouter(prefix="/api/defaults", tags=["scenarios"])

# a tuning spec's own scenario, its bounds and its scenario list are the scenario's and the controller's
_NOT_TUNING_SETTINGS = {"controller", "scenario", "bounds", "scenarios"}


class DefaultsPublic(BaseModel):
    scenario: dict[str, Any] = Field(description="A scenario's fields as they are when left out (null: off)")
    tuning: dict[str, Any] = Field(description="A tuning spec's settings as they are when left out (null: off)")


@router.get("", response_model=DefaultsPublic, summary="What a scenario's and a tuning's left-out fields are")
def defaults() -> DefaultsPublic:
    tuning = TuningSpec.model_construct().model_dump(mode="json", exclude=_NOT_TUNING_SETTINGS)
    return DefaultsPublic(scenario=scenario_defaults(), tuning=tuning)
