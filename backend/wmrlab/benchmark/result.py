"""What a benchmark keeps of every cell: the tuning's best gains and objective and its anytime curve."""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from wmrlab.tuning.result import TuningResult


@dataclass(frozen=True)
class CellResult:
    """One tuning of the benchmark. anytime: [simulations spent, best objective so far] after each generation."""

    controller: str
    scenario: str
    optimizer: str
    seed: int
    best_objective: float
    best_gains: dict[str, float]
    evaluations: int
    elapsed: float
    stopped_by: str
    diverged_best: bool
    anytime: list[list[float]]
    front: list[dict] | None = None  # NSGA-II's non-dominated gain sets (a Pareto cell)

    @property
    def key(self) -> str:
        return cell_key(self.controller, self.scenario, self.optimizer, self.seed)

    @classmethod
    def of(cls, controller: str, scenario: str, optimizer: str, seed: int, result: TuningResult) -> CellResult:
        bests = np.minimum.accumulate([r.best for r in result.history])
        anytime = [[int(r.evaluations), float(b)] for r, b in zip(result.history, bests)]
        return cls(controller=controller, scenario=scenario, optimizer=optimizer, seed=seed,
                   best_objective=result.best_objective, best_gains=dict(result.best_gains),
                   evaluations=result.evaluations, elapsed=result.elapsed, stopped_by=result.stopped_by,
                   diverged_best=result.diverged_best, anytime=anytime, front=result.front)

    @classmethod
    def from_dict(cls, data: dict) -> CellResult:
        return cls(**data)

    def as_dict(self) -> dict:
        return asdict(self)


def cell_key(controller: str, scenario: str, optimizer: str, seed: int) -> str:
    return f"{controller}|{scenario}|{optimizer}|{seed}"


def best_so_far_at(anytime: list[list[float]], spent: np.ndarray) -> np.ndarray:
    """The best objective after `spent` simulations (a step function; inf before the first generation)."""
    points = np.asarray(anytime, dtype=float).reshape(-1, 2)
    index = np.searchsorted(points[:, 0], spent, side="right") - 1
    return np.where(index >= 0, points[np.clip(index, 0, None), 1], np.inf)
