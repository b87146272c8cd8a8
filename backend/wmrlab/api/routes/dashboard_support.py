"""What the dashboard's forms need to know about each controller: its gains in order, the thesis's GA values
(Tables 5.1, 5.2, 5.9) as the defaults, and Table 4.1's tuning bounds."""

from __future__ import annotations

from fastapi import APIRouter
from pydantic import BaseModel

from wmrlab.core.gains import CONTROLLER_LABELS, CONTROLLERS, gain_names, gains_dict, thesis_gains
from wmrlab.tuning.bounds import default_bounds

router = APIRouter(prefix="/api/controllers", tags=["controllers"])


class GainPublic(BaseModel):
    name: str
    thesis: float
    bounds: tuple[float, float]


class ControllerPublic(BaseModel):
    name: str
    label: str
    gains: list[GainPublic]


@router.get("", response_model=list[ControllerPublic], summary="Controllers, their gains and default bounds")
def list_controllers() -> list[ControllerPublic]:
    out = []
    for controller in CONTROLLERS:
        thesis = gains_dict(thesis_gains(controller))
        bounds = default_bounds(controller)
        out.append(ControllerPublic(
            name=controller, label=CONTROLLER_LABELS[controller],
            gains=[GainPublic(name=g, thesis=thesis[g], bounds=bounds[g]) for g in gain_names(controller)],
        ))
    return out
