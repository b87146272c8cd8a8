"""Tree-structured Parzen Estimator (Bergstra et al. 2011) on optuna's TPESampler, ask/tell.

Each free gain is a float in [0, 1] (scaled to its bounds); `population` trials are asked at once and
proposed from one fit of the model to the trials completed before the batch (`tpe_batch`), each the best
of its own candidates, so that a batch spreads out. The first `startup_trials` are random draws, as
optuna's default. With `multivariate = false` optuna samples each gain on its own, one trial at a time.
"""

from __future__ import annotations

import warnings

import numpy as np
import optuna

from wmrlab.tuning.optimizers.base import Population, SearchSpace
from wmrlab.tuning.optimizers.tpe_batch import BatchTPESampler


class TPEOptimizer:
    def __init__(self, spec, space: SearchSpace, seed: int):
        optuna.logging.set_verbosity(optuna.logging.WARNING)
        settings = spec.optimizer
        self.space = space
        self.population = spec.population
        self.distributions = {f"g{i}": optuna.distributions.FloatDistribution(0.0, 1.0)
                              for i in range(space.dimension)}
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # multivariate is flagged experimental
            self.sampler = BatchTPESampler(seed=seed, n_startup_trials=settings.startup_trials,
                                           n_ei_candidates=settings.candidates,
                                           multivariate=settings.multivariate, constant_liar=False)
        self.study = optuna.create_study(direction="minimize", sampler=self.sampler)
        self._trials: list = []

    def ask(self) -> np.ndarray:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            self.sampler.next_batch(self.population)
            self._trials = [self.study.ask(self.distributions) for _ in range(self.population)]
        unit = np.array([[t.params[name] for name in self.distributions] for t in self._trials])
        return self.space.from_unit(unit.reshape(len(self._trials), self.space.dimension))

    def tell(self, genes: np.ndarray, objective: np.ndarray) -> list[Population]:
        for trial, value in zip(self._trials, objective):
            self.study.tell(trial, float(value))
        return [Population(genes=genes, objective=np.asarray(objective, dtype=float))]

    def close(self) -> None:
        pass
