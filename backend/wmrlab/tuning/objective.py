"""The objective of a whole population at once, through the core's parallel batch path.

J(gains) = Σ_s w_s · metric_s(gains) over the spec's scenarios, the metric one of ITAE (eq. 4.70, the
thesis's), IAE, ISE or RMS e_pose.

A run that diverges (the core stops it early) or yields a non-finite objective gets a finite penalty
instead: DIVERGED · (2 − f), f ∈ [0, 1] the weighted fraction of the horizons it survived. Every penalty
exceeds every converged objective (those are capped at DIVERGED), and among diverged runs the one that
lasted longer ranks better, so the search is pulled towards stability. pygad 3.9 rejects a NaN fitness,
and a finite penalty keeps the history's statistics finite. The spec's `[constraints]` (peak current or torque,
saturation time) multiply the objective of an individual that breaks them (`wmrlab.tuning.constraints`), and
may set the divergence penalty.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from wmrlab.core.gains import gain_names, gains_matrix
from wmrlab.core.simulate import simulate_batch
from wmrlab.scenario.schema import ScenarioSpec
from wmrlab.tuning.constraints import DIVERGED, NO_CONSTRAINTS, ConstraintsSpec


def divergence_penalty(spec) -> float:
    """The objective below which a run of `spec` converged (its constraints' `divergence`, else DIVERGED)."""
    return spec.constraints.divergence if spec.constraints is not None else DIVERGED


@dataclass(frozen=True)
class PopulationScore:
    """Objective per individual (penalised where it diverged) and which individuals diverged; `second`, the
    weighted second metric of a Pareto front (penalised alike), when one was asked for."""

    objective: np.ndarray
    diverged: np.ndarray
    second: np.ndarray | None = None


class PopulationObjective:
    """J for each row of a (P, n_gains) array of one controller's gains, in `gain_names` order."""

    def __init__(self, controller: str, scenarios: list[tuple[ScenarioSpec, float]], metric: str,
                 second: str | None = None, constraints: ConstraintsSpec = NO_CONSTRAINTS):
        self.controller = controller
        self.metric = metric
        self.second = second
        self.constraints = constraints
        self._setups = [(spec.to_setup(), float(weight)) for spec, weight in scenarios]
        self._total_weight = sum(w for _, w in self._setups)

    def __call__(self, genes: np.ndarray) -> PopulationScore:
        rows = gains_matrix(self.controller, np.asarray(genes, dtype=float))
        total = np.zeros(rows.shape[0])
        second = np.zeros(rows.shape[0])
        survived = np.zeros(rows.shape[0])
        diverged = np.zeros(rows.shape[0], dtype=bool)
        violation = np.zeros(rows.shape[0])
        for setup, weight in self._setups:
            batch = simulate_batch(setup, rows)
            if self.constraints.any:
                violation = np.maximum(violation, self.constraints.violation(batch))
            failed = batch["diverged"] > 0
            total += weight * batch[self.metric]
            if self.second is not None:
                second += weight * batch[self.second]
            fraction = np.where(failed, np.clip(batch["diverged_at"] / setup.duration, 0.0, 1.0), 1.0)
            survived += weight * fraction
            diverged |= failed
        diverged |= ~np.isfinite(total) | ~np.isfinite(second)
        survived /= self._total_weight
        limit = self.constraints.divergence
        penalty = limit * (2.0 - survived)
        kept = self.constraints.penalise(np.minimum(total, limit), violation)
        objective = np.where(diverged, penalty, np.minimum(kept, limit))
        if self.second is None:
            return PopulationScore(objective=objective, diverged=diverged)
        return PopulationScore(objective=objective, diverged=diverged,
                               second=np.where(diverged, penalty, np.minimum(second, limit)))

    @classmethod
    def for_spec(cls, spec, second: str | None = None) -> PopulationObjective:
        """The objective a TuningSpec names, with its constraints (and a second metric for a Pareto front)."""
        return cls(spec.controller, spec.scenarios, spec.objective, second, spec.constraints or NO_CONSTRAINTS)

    def of(self, gains: dict[str, float]) -> float:
        """J of one gain set, every gain of the controller given."""
        row = np.array([[gains[name] for name in gain_names(self.controller)]])
        return float(self(row).objective[0])
