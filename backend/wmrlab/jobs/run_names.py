"""Run names per controller: a scenario's name given to several controllers' runs names each run by its own
controller, so that one controller's name never lands on another's run.

A preset's name starts with its controller's label ("BSC, eight, [1, 2, π/2]"); the rest is the scenario's
part, and each run gets its own label before it ("BSC+NPID, eight, [1, 2, π/2]"). A name without that prefix
is the scenario's part as a whole ("my test" → "BSC+NPID, my test").
"""

from __future__ import annotations

from wmrlab.core import controllers

MAX_NAME = 200  # a scenario name's longest (wmrlab.scenario.schema)


def _label(controller: str | None) -> str | None:
    return controllers.get(controller).label if controller in controllers.names() else None


def scenario_part(name: str, own: str | None) -> str:
    """`name` without its own controller's label in front."""
    label = _label(own)
    if label and name.startswith(f"{label}, "):
        return name[len(label) + 2:]
    return name


def run_name(name: str | None, own: str | None, controller: str, count: int) -> str | None:
    """The name of `controller`'s run of a scenario named `name` whose own controller is `own` (None when it
    names none), simulated with `count` controllers: kept for its own controller or a lone run, else
    `<label>, <scenario part>`."""
    if not name or controller == own or (own is None and count == 1):
        return name
    return f"{_label(controller) or controller}, {scenario_part(name, own)}"[:MAX_NAME]
