"""Plants other than wmrlab's own equations, chosen by `SimulationSetup.engine` (`[plant] engine`).

The engines live in the core, beside the loop they replace, because a run in one of them is the same run as
any other: the same setup, the same compiled sampled law of the controller, the same metrics and series
(`wmrlab.core.simulate.simulate` dispatches here). Each engine's third-party package is an optional import
confined to its own module of this package (the layering rule allows `mujoco` here and nowhere else in the
core), imported only when a setup names that engine; without it installed, one SpecError names the extra.
"""

from __future__ import annotations

import importlib

from wmrlab.core.engines.spec import ENGINES, PlantEngine
from wmrlab.errors import SpecError

# engine name -> (module of this package that runs it, the Python package it needs, the wmrlab extra)
_MODULES = {"mujoco": ("wmrlab.core.engines.mujoco_plant", "mujoco", "mujoco")}

__all__ = ["ENGINES", "PlantEngine", "engine_module"]


def engine_module(name: str):
    """The module that runs plant engine `name` (its `simulate(setup, ref)`), or SpecError (field
    `plant.engine`) naming the extra to install."""
    if name not in _MODULES:
        raise SpecError("plant.engine", name, f"allowed: {', '.join(ENGINES)}")
    module, package, extra = _MODULES[name]
    try:
        importlib.import_module(package)
    except ImportError:
        raise SpecError("plant.engine", name,
                        f"needs the {package} package: pip install 'wmrlab[{extra}]'") from None
    return importlib.import_module(module)
