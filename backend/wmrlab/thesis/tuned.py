"""The thesis's three GA runs (`experiments/tuning/`) and its RMS tables recomputed with the tuned gains."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path

from wmrlab.core import simulate
from wmrlab.core.gains import CONTROLLER_LABELS, gains_dict, thesis_gains
from wmrlab.paths import experiments_dir
from wmrlab.scenario import load_scenario
from wmrlab.thesis.reproduction import RMS_FIELDS, compared_pair, improvement, reproduce
from wmrlab.tuning import GenerationReport, TuningResult, TuningSpec, run_tuning
from wmrlab.tuning.loading import load_tuning_spec
from wmrlab.tuning.runner import objective_of

THESIS_RUNS = ("bsc_npid", "bsc_pid", "bsc")  # experiments/tuning/<controller>.toml


def thesis_tuning_specs(directory: Path | None = None) -> dict[str, TuningSpec]:
    directory = directory or experiments_dir() / "tuning"
    return {controller: load_tuning_spec(directory / f"{controller}.toml") for controller in THESIS_RUNS}


@dataclass(frozen=True)
class TunedRow:
    """One row of the thesis's RMS tables: tuned gains, the thesis's gains (both by wmrlab) and its print."""

    table: str
    controller: str
    label: str
    trajectory: str
    initial_pose: list[float]
    scenario: str
    tuned: list[float]  # RMS e_x [m], e_y [m], e_θ [rad], e_pose [m]
    thesis_gains: list[float]
    thesis: list[float]

    def as_dict(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class TunedHeadline:
    table: str
    title: str
    tuned: float  # %
    thesis_gains: float  # %
    thesis: float  # %

    def as_dict(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class TunedReproduction:
    results: dict[str, TuningResult]
    thesis_objectives: dict[str, float]  # each run's objective with the thesis's gains
    rows: list[TunedRow]
    headlines: list[TunedHeadline]

    def as_dict(self) -> dict:
        return {
            "tuning": [{"controller": c, "best_gains": r.best_gains, "best_objective": r.best_objective,
                        "thesis_gains": gains_dict(thesis_gains(c)), "thesis_gains_objective":
                            self.thesis_objectives[c], "objective": r.spec.objective, "seed": r.seed,
                        "stopped_by": r.stopped_by, "evaluations": r.evaluations, "elapsed": r.elapsed}
                       for c, r in self.results.items()],
            "rows": [row.as_dict() for row in self.rows],
            "headlines": [h.as_dict() for h in self.headlines],
        }


def reproduce_tuned(on_generation: Callable[[TuningSpec, GenerationReport], None] | None = None,
                    tuning_dir: Path | None = None, thesis_dir: Path | None = None) -> TunedReproduction:
    """Tune the three controllers as the thesis did, then rerun its RMS tables with the tuned gains.

    `on_generation(spec, report)` follows the three runs.
    """
    specs = thesis_tuning_specs(tuning_dir)
    results = {}
    for controller, spec in specs.items():
        report = None if on_generation is None else (lambda r, s=spec: on_generation(s, r))
        results[controller] = run_tuning(spec, on_generation=report)
    thesis_objectives = {c: objective_of(s, gains_dict(thesis_gains(c))) for c, s in specs.items()}
    directory = thesis_dir or experiments_dir() / "thesis"
    baseline = reproduce(directory)
    tuned_rms: dict[str, list[float]] = {}
    rows = []
    for row in baseline.rows:
        if row.scenario not in tuned_rms:
            spec = load_scenario(directory / row.scenario)
            gains = results[spec.controller].best_gains
            metrics = simulate(spec.with_controller(spec.controller, gains).to_setup()).metrics
            tuned_rms[row.scenario] = [getattr(metrics, f) for f in RMS_FIELDS]
        rows.append(TunedRow(
            table=row.table, controller=row.controller, label=CONTROLLER_LABELS[row.controller],
            trajectory=row.trajectory, initial_pose=row.initial_pose, scenario=row.scenario,
            tuned=tuned_rms[row.scenario], thesis_gains=[getattr(row, f) for f in RMS_FIELDS],
            thesis=row.thesis,
        ))
    headlines = []
    for h in baseline.headlines:
        npid, other = compared_pair([r for r in rows if r.table == h.table])
        headlines.append(TunedHeadline(h.table, h.title, improvement(npid.tuned[3], other.tuned[3]), h.ours,
                                       h.thesis))
    return TunedReproduction(results=results, thesis_objectives=thesis_objectives, rows=rows,
                             headlines=headlines)
