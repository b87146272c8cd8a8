"""/api/home: the first screen — whether anything is stored yet, and the thesis's comparison to run if not."""

from __future__ import annotations

from fastapi import APIRouter

from wmrlab.api.deps import ServicesDep
from wmrlab.api.schemas.home import ComparisonScenarioPublic, HomePublic

router = APIRouter(prefix="/api", tags=["service"])

DESCRIPTION = ("wmrlab simulates, GA-tunes and compares trajectory-tracking controllers for a two-wheeled mobile "
               "robot, after the backstepping controllers of Fufa's 2022 thesis.")


@router.get("/home", response_model=HomePublic)
def home(services: ServicesDep) -> HomePublic:
    """The stored runs and jobs counted, and the thesis's comparison: its three controllers on the linear and
    the eight reference from [0, 0, 0] (experiments/thesis/), one simulate job per reference."""
    _, runs = services.runs.list(limit=1)
    jobs = sum(services.jobs.counts().values())
    comparison = services.cached("thesis-comparison", _comparison)
    return HomePublic(description=DESCRIPTION, runs=runs, jobs=jobs, comparison=comparison)


def _comparison() -> list[ComparisonScenarioPublic]:
    from wmrlab.thesis.first_comparison import thesis_comparison

    return [ComparisonScenarioPublic(**c.as_dict()) for c in thesis_comparison()]
