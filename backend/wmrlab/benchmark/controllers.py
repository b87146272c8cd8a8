"""The controllers a benchmark compares by default: every registered controller.

The one place that asks which controllers exist (and, through the tuning spec's defaults, their GA bounds,
`wmrlab.tuning.bounds`): today the core's gain classes.
"""

from __future__ import annotations

from wmrlab.core.gains import CONTROLLERS


def registered_controllers() -> tuple[str, ...]:
    """Names of every registered controller, in registration order."""
    return tuple(CONTROLLERS)
