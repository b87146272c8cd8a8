"""GET /api/controllers: every registered controller with its gains (unit, symbol, default value,
default tuning bounds), colour, label and the equations it cites; the dashboard reads its forms and colours
from here."""

from __future__ import annotations

from fastapi import APIRouter

from wmrlab.api.schemas.controllers import ControllerPublic
from wmrlab.core import controllers

router = APIRouter(prefix="/api/controllers", tags=["controllers"])


@router.get("", response_model=list[ControllerPublic], summary="Controllers, their gains and default bounds")
def list_controllers() -> list[ControllerPublic]:
    return [ControllerPublic.of(controller) for controller in controllers.all()]
