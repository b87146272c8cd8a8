"""A robot of one's own as a file: `robot = "myrobot.toml"` in a scenario file read by the command line names
a TOML or JSON file (relative to the scenario file) whose `[robot]` table is put in its place, as
`wmrlab identify -o myrobot.toml` writes it; the file's `[actuator]` table (a velocity-commanded robot's
servo), if it has one, becomes the scenario's actuator unless the scenario has an `actuator` of its own, which
wins. The REST API takes the tables themselves, never a file."""

from __future__ import annotations

import json
import tomllib
from pathlib import Path

from wmrlab.errors import SpecError

ROBOT_FILE_SUFFIXES = (".toml", ".json")
MAX_ROBOT_FILE_BYTES = 1 << 20


def is_robot_file(value: object) -> bool:
    return isinstance(value, str) and value.lower().endswith(ROBOT_FILE_SUFFIXES)


def read_robot_document(path: Path, field: str = "robot") -> tuple[dict, dict | None]:
    """The `[robot]` table of a robot file and its `[actuator]` table (None without one); a SpecError naming
    `field` when it cannot be read, has no `[robot]` table or an `actuator` that is not a table."""
    try:
        if path.stat().st_size > MAX_ROBOT_FILE_BYTES:
            raise SpecError(field, str(path), f"a robot file of at most {MAX_ROBOT_FILE_BYTES} bytes")
        text = path.read_text(encoding="utf-8")
        document = tomllib.loads(text) if path.suffix.lower() == ".toml" else json.loads(text)
    except (OSError, UnicodeDecodeError) as exc:
        reason = getattr(exc, "strerror", None) or exc
        raise SpecError(field, str(path), f"a robot file (.toml or .json with a [robot] table) that can be "
                                          f"read; {reason}") from None
    except (tomllib.TOMLDecodeError, json.JSONDecodeError) as exc:
        raise SpecError(field, str(path), f"a valid {path.suffix[1:].upper()} robot file: {exc}") from None
    table = document.get("robot") if isinstance(document, dict) else None
    if not isinstance(table, dict):
        raise SpecError(field, str(path),
                        "a robot file with a [robot] table of parameters (mass, inertia, …)")
    actuator = document.get("actuator")
    if actuator is not None and not isinstance(actuator, dict):
        raise SpecError(field, str(path), "a robot file whose actuator, if any, is an [actuator] table "
                                          "(type = \"velocity_servo\", …)")
    return table, actuator


def read_robot_file(path: Path, field: str = "robot") -> dict:
    """The `[robot]` table of a robot file (`read_robot_document`)."""
    return read_robot_document(path, field)[0]


def inline_robot_file(data: dict, directory: Path) -> dict:
    """A scenario document whose `robot` names a robot file: that file's `[robot]` table in its place, and its
    `[actuator]` table as the scenario's `actuator` when the scenario has none of its own (the scenario's own
    wins)."""
    value = data.get("robot")
    if not is_robot_file(value):
        return data
    robot, actuator = read_robot_document((directory / value).expanduser())
    inlined = {**data, "robot": robot}
    if actuator is not None and "actuator" not in data:
        inlined["actuator"] = actuator
    return inlined
