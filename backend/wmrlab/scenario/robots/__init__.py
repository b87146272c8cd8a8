"""Robot presets, one module per robot: `robot = "turtlebot3_burger"` in a scenario, `wmrlab robots`."""

from __future__ import annotations

from wmrlab.errors import SpecError
from wmrlab.scenario.robots import clearpath_husky, pioneer_3dx, thesis, turtlebot3_burger, turtlebot3_waffle_pi
from wmrlab.scenario.robots.base import RobotPreset

_PRESETS: dict[str, RobotPreset] = {m.PRESET.name: m.PRESET for m in (
    thesis, turtlebot3_burger, turtlebot3_waffle_pi, pioneer_3dx, clearpath_husky)}


def names() -> tuple[str, ...]:
    return tuple(_PRESETS)


def get(name: str) -> RobotPreset:
    if name not in _PRESETS:
        raise SpecError("robot", name, f"allowed: a table of parameters or one of {', '.join(_PRESETS)}")
    return _PRESETS[name]


def all() -> tuple[RobotPreset, ...]:  # noqa: A001 - the registry's listing, as `controllers.all()`
    return tuple(_PRESETS.values())


__all__ = ["RobotPreset", "all", "get", "names"]
