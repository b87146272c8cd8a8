"""The controllers a benchmark compares: any registered controller by name, and by default every one whose law
runs in the compiled loop.

The one place that asks which controllers exist (and, through the tuning spec's defaults, their GA bounds,
`wmrlab.tuning.bounds`): today the core's gain classes. A Python-level law (NMPC) costs orders of magnitude
more per simulation, so a benchmark takes it only when its spec names it.
"""

from __future__ import annotations

from wmrlab.core import controllers
from wmrlab.core.gains import CONTROLLERS


def registered_controllers() -> tuple[str, ...]:
    """Names of every registered controller, in registration order."""
    return tuple(CONTROLLERS)


def default_controllers() -> tuple[str, ...]:
    """The controllers a spec without `controllers` compares: every registered one compiled into the loop."""
    compiled = {controller.name for controller in controllers.all() if controller.compiled}
    return tuple(name for name in registered_controllers() if name in compiled)
