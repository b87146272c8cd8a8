"""What kind of campaign a spec is, as its index lists it: a sweep (one grid axis), a grid (several), Monte Carlo
(random draws only), or a grid of Monte Carlo draws."""

from __future__ import annotations

from typing import Any

from wmrlab.campaigns.vary import VarySpec


def campaign_kind(spec: dict[str, Any]) -> str:
    """The kind of a normalised campaign spec (`CampaignSpec.normalised()`)."""
    vary = VarySpec.model_validate(spec["vary"])
    grid, draws = vary.grid_axes(), vary.random_axes()
    shape = "sweep" if len(grid) == 1 else f"{len(grid)}-D grid"
    if grid and draws:
        return f"{shape} × Monte Carlo"
    return "Monte Carlo" if draws else shape
