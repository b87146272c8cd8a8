"""The best distinct gain sets a tuning has scored, kept as it runs: what `[validate]` re-simulates in another
engine when the generations' bests alone are too few (a GA whose first best is never beaten has one)."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from wmrlab.core.gains import gain_names
from wmrlab.tuning.objective import PopulationScore
from wmrlab.tuning.validate_spec import MAX_VALIDATED


class Leaders:
    """`objective` (genes → PopulationScore) that also keeps the `top` best distinct converged rows it scores.

    `entries()` gives them best first as {"gains", <metric>: objective}, the layout of a front's entries.
    """

    def __init__(self, objective: Callable[[np.ndarray], PopulationScore], controller: str, metric: str,
                 top: int = MAX_VALIDATED):
        self.objective = objective
        self.names = gain_names(controller)
        self.metric = metric
        self.top = top
        self._kept: dict[tuple[float, ...], float] = {}

    def __call__(self, genes: np.ndarray) -> PopulationScore:
        score = self.objective(genes)
        for row, value, diverged in zip(np.asarray(genes, dtype=float), score.objective, score.diverged):
            key = tuple(float(g) for g in row)
            if not diverged and np.isfinite(value) and value < self._kept.get(key, np.inf):
                self._kept[key] = float(value)
        if len(self._kept) > 2 * self.top:  # prune now and then, not at every batch
            self._kept = dict(sorted(self._kept.items(), key=lambda item: item[1])[:self.top])
        return score

    def entries(self) -> list[dict]:
        best = sorted(self._kept.items(), key=lambda item: item[1])[:self.top]
        return [{"gains": dict(zip(self.names, key)), self.metric: value} for key, value in best]
