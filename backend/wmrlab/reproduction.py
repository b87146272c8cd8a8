"""Reproducing the thesis's RMS tables 5.3–5.15 with its GA gains, beside the printed values."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from pathlib import Path

from wmrlab.core import simulate
from wmrlab.core.gains import CONTROLLER_LABELS
from wmrlab.paths import experiments_dir
from wmrlab.spec import ScenarioSpec, load_document, load_scenario

RMS_FIELDS = ("rms_ex", "rms_ey", "rms_eth", "rms_epose")


@dataclass(frozen=True)
class ReproducedRow:
    table: str
    controller: str
    label: str
    trajectory: str
    initial_pose: list[float]
    scenario: str
    rms_ex: float
    rms_ey: float
    rms_eth: float
    rms_epose: float
    thesis: list[float]

    @property
    def deviation(self) -> list[float]:
        """Relative deviation from the thesis per column, (ours − thesis)/thesis."""
        ours = [self.rms_ex, self.rms_ey, self.rms_eth, self.rms_epose]
        return [(o - t) / t if t else math.inf for o, t in zip(ours, self.thesis)]

    def as_dict(self) -> dict:
        data = asdict(self)
        data["deviation"] = self.deviation
        return data


@dataclass(frozen=True)
class Headline:
    table: str
    title: str
    thesis: float  # %
    ours: float  # %

    def as_dict(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class Reproduction:
    rows: list[ReproducedRow]
    headlines: list[Headline]


def improvement(best: float, other: float) -> float:
    """Reduction of `other` by `best` in percent, as in Tables 5.10–5.15."""
    return 100.0 * (other - best) / other


def reproduce(directory: Path | None = None) -> Reproduction:
    """Simulate every scenario of the thesis's tables (each once) and pair it with the printed values."""
    directory = directory or experiments_dir() / "thesis"
    tables = load_document(directory / "tables.toml")
    cache: dict[str, tuple[ScenarioSpec, object]] = {}
    rows = []
    for entry in tables["row"]:
        name = entry["scenario"]
        if name not in cache:
            spec = load_scenario(directory / name)
            cache[name] = (spec, simulate(spec.to_setup()).metrics)
        spec, metrics = cache[name]
        rows.append(ReproducedRow(
            table=entry["table"], controller=spec.controller, label=CONTROLLER_LABELS[spec.controller],
            trajectory=spec.trajectory.type, initial_pose=list(spec.initial_pose), scenario=name,
            **{f: getattr(metrics, f) for f in RMS_FIELDS}, thesis=list(entry["thesis"]),
        ))
    headlines = []
    for entry in tables.get("headline", []):
        pair = [r for r in rows if r.table == entry["table"]]
        npid = next(r for r in pair if r.controller == "bsc_npid")
        other = next(r for r in pair if r.controller != "bsc_npid")
        headlines.append(Headline(entry["table"], entry["title"], entry["thesis"],
                                  improvement(npid.rms_epose, other.rms_epose)))
    return Reproduction(rows=rows, headlines=headlines)
