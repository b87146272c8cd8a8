"""Reproducing the thesis's RMS tables 5.3–5.15 with its GA gains, beside the printed values."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from pathlib import Path

from wmrlab.core import simulate
from wmrlab.core.gains import CONTROLLER_LABELS
from wmrlab.paths import experiments_dir
from wmrlab.scenario import ScenarioSpec, load_document, load_scenario

RMS_FIELDS = ("rms_ex", "rms_ey", "rms_eth", "rms_epose")


@dataclass(frozen=True)
class ReproducedRow:
    """One row of Tables 5.3–5.15 simulated with the thesis's gains: RMS e_x [m], e_y [m], e_θ [rad],
    e_pose [m], the thesis's printed four, and per column the relative deviation (ours − thesis)/thesis
    (None where the thesis prints 0). The API's /api/thesis answers these rows as they are."""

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
    deviation: list[float | None]

    @classmethod
    def of(cls, *, thesis: list[float], **values) -> ReproducedRow:
        ours = [values[f] for f in RMS_FIELDS]
        return cls(**values, thesis=thesis, deviation=relative_deviation(ours, thesis))

    def as_dict(self) -> dict:
        return asdict(self)


def relative_deviation(ours: list[float], thesis: list[float]) -> list[float | None]:
    """(ours − thesis)/thesis per column; None where the thesis's value is 0 (or the result is not finite)."""
    out: list[float | None] = []
    for o, t in zip(ours, thesis):
        value = (o - t) / t if t else math.inf
        out.append(value if math.isfinite(value) else None)
    return out


@dataclass(frozen=True)
class Headline:
    """A reduction of RMS e_pose that the thesis states (Tables 5.10, 5.11, 5.13, 5.14), recomputed [%]."""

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
        rows.append(ReproducedRow.of(
            table=entry["table"], controller=spec.controller, label=CONTROLLER_LABELS[spec.controller],
            trajectory=spec.trajectory.type, initial_pose=list(spec.initial_pose), scenario=name,
            **{f: getattr(metrics, f) for f in RMS_FIELDS}, thesis=list(entry["thesis"]),
        ))
    headlines = []
    for entry in tables.get("headline", []):
        npid, other = compared_pair([r for r in rows if r.table == entry["table"]])
        headlines.append(Headline(entry["table"], entry["title"], entry["thesis"],
                                  improvement(npid.rms_epose, other.rms_epose)))
    return Reproduction(rows=rows, headlines=headlines)


def compared_pair(rows):
    """(BSC+NPID's row, the other controller's row) of one comparison table."""
    npid = next(r for r in rows if r.controller == "bsc_npid")
    other = next(r for r in rows if r.controller != "bsc_npid")
    return npid, other
