"""GET /api/robots: the robot presets with their bodies, motors and what `as_built` adds; the dashboard's
scenario form reads it."""

from __future__ import annotations

from fastapi import APIRouter

from wmrlab.api.schemas.robots import RobotPresetPublic
from wmrlab.scenario import robots

router = APIRouter(prefix="/api/robots", tags=["scenarios"])


@router.get("", response_model=list[RobotPresetPublic], summary="Robot presets and the robot as built")
def list_robots() -> list[RobotPresetPublic]:
    return [RobotPresetPublic.of(preset) for preset in robots.all()]
