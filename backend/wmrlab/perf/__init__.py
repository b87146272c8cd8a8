"""Speed and memory figures behind `wmrlab bench` (perf, not the controllers benchmark): each figure is printed beside a baseline measured in the same run.

Every module here exposes `figures(quick: bool) -> list[dict]`, each dict with `name`, `value`, `unit` and
optionally `baseline`, `ratio`, `note`.
"""

from __future__ import annotations

import importlib

MODULES = ("core", "tuning", "service", "campaign", "cli", "plugins", "realism", "engine", "deploy", "scaleout",
           "benchmark", "reliability", "nmpc")
# slow modules that run only when named (`wmrlab bench --only scaleout`)
ON_REQUEST = ("scaleout", "benchmark", "reliability")


def measure(quick: bool = False, only: tuple[str, ...] = ()) -> dict:
    figures = []
    for name in MODULES:
        if (only and name not in only) or (not only and name in ON_REQUEST):
            continue
        try:
            module = importlib.import_module(f"wmrlab.perf.{name}")
        except ModuleNotFoundError as exc:
            if exc.name != f"wmrlab.perf.{name}":
                raise
            continue
        figures.extend(module.figures(quick=quick))
    return {"figures": figures}
