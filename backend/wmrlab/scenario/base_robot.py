"""The base robot an identification or a replay takes a log's robot to be: a robot preset's name, a robot
file (`.toml` or `.json` with a `[robot]` table, as `wmrlab identify -o` writes it) or, from Python, a
`[robot]` table itself; with the velocity servo and the DC motor that go with it."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING

from wmrlab.errors import SpecError

if TYPE_CHECKING:
    from wmrlab.core.motor import Actuator
    from wmrlab.core.robot import RobotParams

TABLE = "a [robot] table"  # what a base given as a table is called in reports


def built(spec, table: Mapping, prefix: str):
    """`spec(**table).build()`, a table's invalid fields named as a scenario's (`prefix`.field)."""
    from pydantic import ValidationError

    from wmrlab.scenario.errors import SpecValidationError, describe_errors

    try:
        return spec(**table).build()
    except ValidationError as exc:
        raise SpecValidationError(describe_errors(exc, prefix=prefix)) from None


def _check(value: object, field: str) -> None:
    if not isinstance(value, (str, Mapping)):
        raise SpecError(field, type(value).__name__, "a robot preset's name, a robot file (.toml or .json) "
                                                     "or a [robot] table")


def base_robot(value: str | Mapping, field: str = "robot") -> tuple[str, RobotParams]:
    """(name, RobotParams) of a preset's name, a robot file or a [robot] table (named `TABLE`); a SpecError
    naming `field` (or the table's field) when it is none of them."""
    from wmrlab.scenario import robots
    from wmrlab.scenario.robot import RobotSpec
    from wmrlab.scenario.robot_file import is_robot_file, read_robot_file

    _check(value, field)
    if isinstance(value, Mapping):
        return TABLE, built(RobotSpec, value, "robot")
    if is_robot_file(value):
        return value, built(RobotSpec, read_robot_file(Path(value), field), "robot")
    return value, robots.get(value).robot


def base_servo(value: str | Mapping, field: str = "robot") -> Actuator:
    """The velocity servo of the base robot: a robot file's `[actuator]` table of type velocity_servo, or the
    preset's servo if it has one, else wmrlab's assumed servo."""
    from wmrlab.core.motor import Actuator
    from wmrlab.scenario import robots
    from wmrlab.scenario.realism import ActuatorSpec
    from wmrlab.scenario.robot_file import is_robot_file, read_robot_document

    _check(value, field)
    if isinstance(value, str) and is_robot_file(value):
        table = read_robot_document(Path(value), field)[1]
        if table is not None and table.get("type") == "velocity_servo":
            return built(ActuatorSpec, table, "actuator")
    preset = robots.get(value) if isinstance(value, str) and value in robots.names() else None
    return preset.servo if preset is not None and preset.servo is not None else Actuator("velocity_servo")


def base_motor(value: str | Mapping) -> Actuator | None:
    """The preset's DC motor (whose gear ratio and limits an identification of the motors keeps), None for a
    robot file or a table (wmrlab's motor then)."""
    from wmrlab.scenario import robots

    return robots.get(value).motor if isinstance(value, str) and value in robots.names() else None
