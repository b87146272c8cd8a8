"""What each field of a scenario is when the scenario leaves it out: the defaults of `ScenarioSpec` and its
tables, as JSON. The robot table is given whole (its wheel figures too, which a scenario's dump leaves out while
they keep their defaults)."""

from __future__ import annotations

from typing import Any

from wmrlab.scenario.robot import RobotSpec
from wmrlab.scenario.schema import ScenarioSpec

_REQUIRED = {"controller"}


def scenario_defaults() -> dict[str, Any]:
    data = ScenarioSpec.model_construct().model_dump(mode="json", exclude=_REQUIRED)
    robot = RobotSpec().build().as_dict()
    data["robot"] = {**robot, "wheel_friction": list(robot["wheel_friction"])}
    return data
