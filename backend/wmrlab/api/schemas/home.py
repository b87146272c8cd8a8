"""Response body of /api/home: what the first screen needs to know and offer."""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel


class ComparisonScenarioPublic(BaseModel):
    """One scenario of the thesis's comparison, ready for POST /api/jobs (kind simulate) with its controllers."""

    reference: str
    scenario: dict[str, Any]
    controllers: list[str]


class HomePublic(BaseModel):
    description: str
    runs: int
    jobs: int
    comparison: list[ComparisonScenarioPublic]
