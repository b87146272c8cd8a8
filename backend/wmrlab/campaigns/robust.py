"""Robust tuning: a GA (wmrlab.tuning) whose objective is a campaign's mean or worst-case objective.

J(gains) = mean_s m_s(gains) or max_s m_s(gains) over a fixed subset of the campaign's samples s (drawn once
with the campaign's seed, so every generation is scored on the same samples and the GA's comparisons are
fair), m the tuning's objective metric (ITAE, eq. 4.70, by default). An individual that diverges on any
sample gets the tuning's divergence penalty DIVERGED · (2 − f), f the mean fraction of the horizon survived,
so it ranks below every individual that converges everywhere (see `wmrlab.tuning.objective`).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from wmrlab.campaigns.controllers import CampaignController
from wmrlab.campaigns.expansion import SampleSet, expand
from wmrlab.campaigns.quantities import apply_to_setup
from wmrlab.campaigns.runner import fresh_seed
from wmrlab.campaigns.spec import CampaignSpec
from wmrlab.core.ensemble import simulate_ensemble
from wmrlab.core.gains import CONTROLLERS, gain_names
from wmrlab.tuning import GenerationReport, TuningResult, run_tuning
from wmrlab.tuning.objective import DIVERGED, PopulationScore

_SUBSET_STREAM = 0x726F6275  # separates the subset's draw from the samples' own


def tuning_subset(count: int, size: int, seed: int) -> np.ndarray:
    """`size` distinct sample indices out of `count` (all of them when size >= count), sorted."""
    if size >= count:
        return np.arange(count)
    rng = np.random.default_rng(np.random.SeedSequence([seed, _SUBSET_STREAM]))
    return np.sort(rng.choice(count, size=size, replace=False))


class CampaignObjective:
    """J for each row of a (P, n_gains) array of the target controller's gains, in `gain_names` order."""

    def __init__(self, target: CampaignController, samples: SampleSet, subset: np.ndarray, metric: str,
                 statistic: str):
        self.controller = target.controller
        self.metric = metric
        self.statistic = statistic
        base = target.scenario.to_setup()
        self.duration = base.duration
        self._setups = [apply_to_setup(base, samples.parameters(int(i))) for i in subset]
        self._gains = CONTROLLERS[self.controller]
        self._names = gain_names(self.controller)

    @property
    def samples(self) -> int:
        return len(self._setups)

    def __call__(self, genes: np.ndarray) -> PopulationScore:
        genes = np.atleast_2d(np.asarray(genes, dtype=float))
        batch = []
        for row in genes:
            gains = self._gains(**{name: float(v) for name, v in zip(self._names, row)})
            batch.extend(setup.with_gains(gains) for setup in self._setups)
        result = simulate_ensemble(batch)
        shape = (genes.shape[0], self.samples)
        values = result[self.metric].reshape(shape)
        failed = (result["diverged"] > 0).reshape(shape)
        survived = np.where(failed, np.clip(result["diverged_at"].reshape(shape) / self.duration, 0.0, 1.0), 1.0)
        combined = values.mean(axis=1) if self.statistic == "mean" else values.max(axis=1)
        diverged = failed.any(axis=1) | ~np.isfinite(combined)
        objective = np.where(diverged, DIVERGED * (2.0 - survived.mean(axis=1)), np.minimum(combined, DIVERGED))
        return PopulationScore(objective=objective, diverged=diverged)

    def of(self, gains: dict[str, float]) -> float:
        return float(self(np.array([[gains[name] for name in self._names]])).objective[0])


@dataclass(frozen=True)
class RobustTuning:
    """The GA's result, the samples it was scored on, and J of the target's gains before tuning."""

    target: str
    statistic: str
    seed: int
    subset: list[int]
    result: TuningResult
    start_objective: float

    @property
    def label(self) -> str:
        return f"{self.target} (robust {self.statistic})"

    def as_dict(self) -> dict:
        tuning = self.result.as_dict()
        tuning.pop("spec", None)
        return {"target": self.target, "label": self.label, "statistic": self.statistic, "seed": self.seed,
                "subset": self.subset, "start_objective": self.start_objective, **tuning}


def run_robust_tuning(spec: CampaignSpec, on_generation: Callable[[GenerationReport], None] | None = None,
                      should_stop: Callable[[], bool] | None = None, resume: dict[str, Any] | None = None,
                      seed: int | None = None) -> RobustTuning:
    """Tune the `[tuning]` table's controller against the campaign, with `seed` (else the campaign's, else one
    drawn afresh). `resume`, the `result.checkpoint` of a stopped run with the same seed, goes on where it
    stopped (`run_tuning`), to the gains and history of a run never stopped."""
    if spec.tuning is None:
        raise ValueError("the campaign has no [tuning] table")
    robust = spec.tuning
    if seed is None:
        seed = spec.seed if spec.seed is not None else fresh_seed()
    samples = expand(spec, seed)
    subset = tuning_subset(len(samples), robust.samples, seed)
    target = next(c for c in spec.controllers if c.label == robust.target)
    objective = CampaignObjective(target, samples, subset, robust.spec.objective, robust.statistic)
    result = run_tuning(robust.spec, on_generation=on_generation, should_stop=should_stop, objective=objective,
                        resume=resume)
    return RobustTuning(target=target.label, statistic=robust.statistic, seed=seed,
                        subset=[int(i) for i in subset], result=result, start_objective=objective.of(target.gains))


def with_tuned(spec: CampaignSpec, tuning: RobustTuning) -> CampaignSpec:
    """The campaign with the robustly tuned gains as one more controller entry, beside the others."""
    target = next(c for c in spec.controllers if c.label == tuning.target)
    scenario = target.scenario.with_controller(target.controller, tuning.result.best_gains)
    return spec.with_seed(tuning.seed).with_controller(tuning.label, scenario)
