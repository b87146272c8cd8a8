"""The thesis's comparison in one click: its three controllers (BSC, BSC+PID, BSC+NPID with their GA gains) on
the linear reference (eq. 5.1) and on the eight (eq. 5.2), both from [0, 0, 0] as in Tables 5.10 and 5.11 —
what the dashboard offers on a first visit to an empty database."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from wmrlab.paths import experiments_dir
from wmrlab.scenario import ScenarioSpec, load_document
from wmrlab.thesis.tuned import THESIS_RUNS

REFERENCES = ("linear", "eight")  # experiments/thesis/<reference>-origin-<controller>.toml
_PER_CONTROLLER = ("controller", "gains", "name")


@dataclass(frozen=True)
class ComparisonScenario:
    """One reference's scenario (without controller, gains or name) and the controllers to run on it."""

    reference: str
    scenario: dict[str, Any]
    controllers: tuple[str, ...]

    def as_dict(self) -> dict[str, Any]:
        return {"reference": self.reference, "scenario": self.scenario, "controllers": list(self.controllers)}


def thesis_comparison(directory: Path | None = None) -> list[ComparisonScenario]:
    """The two scenarios from the thesis's preset files; every controller's file must agree on the scenario."""
    directory = directory or experiments_dir() / "thesis"
    out = []
    for reference in REFERENCES:
        shared = None
        for controller in THESIS_RUNS:
            document = load_document(directory / f"{reference}-origin-{controller}.toml")
            ScenarioSpec.parse(document)  # a valid scenario, or SpecValidationError naming the field
            scenario = {k: v for k, v in document.items() if k not in _PER_CONTROLLER}
            if shared is not None and scenario != shared:
                raise ValueError(f"{reference}-origin-{controller}.toml differs from the other controllers' scenario")
            shared = scenario
        out.append(ComparisonScenario(reference, shared or {}, THESIS_RUNS))
    return out
