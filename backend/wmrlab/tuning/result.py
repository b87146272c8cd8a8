"""What a tuning run reports: one record per generation and the final result."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from wmrlab.tuning.spec import TuningSpec

STOP_REASONS = ("generations", "target", "stall", "time", "budget", "cancelled")


@dataclass(frozen=True)
class GenerationReport:
    """The population after `generation` (0: the initial population).

    best, mean, worst: objective over the population (diverged individuals count with their penalty);
    best_gains: the gains of this population's best individual (with elitism > 0, the best so far, and
    `best` never increases); evaluations: individuals simulated so far
    (elites and unchanged parents are not simulated again); elapsed [s] since the run started;
    eta [s]: estimated time to the generation limit or the time budget, None before it can be estimated;
    diverged: individuals of this population that diverged (None for generations stored before schema
    revision 0006, which did not keep the count).

    The one record of a generation: the live stream sends it, the database stores it (`tuning_generations`)
    and gives it back, the API answers it in a tuning's history.
    """

    generation: int
    best: float
    mean: float
    worst: float
    best_gains: dict[str, float]
    evaluations: int
    elapsed: float
    eta: float | None
    diverged: int | None = 0

    def as_dict(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class TuningResult:
    """The best gains found, the whole history, why the run stopped and the tuned gains' metrics.

    stopped_by: one of STOP_REASONS. metrics: per scenario {name, weight, content_hash, objective,
    metrics}, the full simulation of that scenario with `best_gains` (content_hash identifies that
    scenario with those gains). seed: the seed used (drawn afresh when the spec gives none). front: for
    NSGA-II, the non-dominated gain sets {gains, <objective>, <against>} sorted by the objective.
    """

    spec: TuningSpec
    best_gains: dict[str, float]
    best_objective: float
    history: list[GenerationReport]
    stopped_by: str
    evaluations: int
    elapsed: float
    metrics: list[dict]
    seed: int = 0
    diverged_best: bool = field(default=False)
    front: list[dict] | None = None
    # a cancelled run's seed, elapsed time and evaluated batches: `run_tuning(resume=…)` goes on from there
    checkpoint: dict | None = field(default=None, repr=False, compare=False)

    def as_dict(self) -> dict:
        return {
            "controller": self.spec.controller,
            "objective": self.spec.objective,
            "seed": self.seed,
            "best_gains": dict(self.best_gains),
            "best_objective": self.best_objective,
            "diverged_best": self.diverged_best,
            "stopped_by": self.stopped_by,
            "evaluations": self.evaluations,
            "elapsed": self.elapsed,
            "history": [report.as_dict() for report in self.history],
            "metrics": [dict(entry) for entry in self.metrics],
            "spec": self.spec.normalised(),
            **({} if self.front is None else {"front": [dict(entry) for entry in self.front]}),
        }
