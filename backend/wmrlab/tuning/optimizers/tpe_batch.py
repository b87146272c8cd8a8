"""optuna's TPESampler proposing a whole batch of trials from one model (Bergstra et al. 2011, section 4).

TPE fits two Parzen estimators to the completed trials, l(x) on the best γ-fraction and g(x) on the rest,
draws `n_ei_candidates` points from l(x) and proposes the one of largest l(x)/g(x). optuna refits both
estimators at every trial it asks, which costs O(trials) in Python each time: about 30 ms a trial at a few
hundred trials, hours over a benchmark. Here the first ask of a batch fits them once on the completed trials,
draws `n_ei_candidates` candidates for every trial of the batch in one call and evaluates l/g on all of them
at once; each trial then gets the best of its own candidates. These are the proposals of optuna's own
TPESampler for a batch asked without the constant liar (no trial completes within a batch, so every trial's
model is the same), computed once instead of `batch` times; the random numbers are drawn in another order.

The first `n_startup_trials` trials, and any optuna without the internals used here, fall back to the
sampler's own behaviour.
"""

from __future__ import annotations

import inspect
from typing import Any

import numpy as np
from optuna.samplers import TPESampler
from optuna.trial import TrialState

try:
    from optuna.samplers._tpe.sampler import _split_trials, default_gamma
except ImportError:  # an optuna whose TPE internals differ: one model per trial, as optuna does
    _split_trials = default_gamma = None


def _internals_match() -> bool:
    """Whether this optuna has the TPE internals `_propose` calls, with the signatures it calls them with
    (optuna 5: `_split_trials(study, trials, n_below)`, `_build_parzen_estimator(..., handle_below)`)."""
    if _split_trials is None:
        return False
    build = getattr(TPESampler, "_build_parzen_estimator", None)
    if build is None or not hasattr(TPESampler, "_compute_acquisition_func"):
        return False
    try:
        split_parameters = inspect.signature(_split_trials).parameters
        build_parameters = inspect.signature(build).parameters
    except (TypeError, ValueError):
        return False
    return len(split_parameters) == 3 and "handle_below" in build_parameters


_BATCHED = _internals_match()


class BatchTPESampler(TPESampler):
    """A TPESampler (multivariate) whose `sample_relative` serves the trials of one batch from one model.

    Call `next_batch(size)` before asking the batch's `size` trials.
    """

    def __init__(self, **options):
        super().__init__(**options)
        self._batch_size = 1
        self._queue: list[dict[str, Any]] = []

    def next_batch(self, size: int) -> None:
        """The next `size` asks form one batch, all proposed from the model of the trials completed now."""
        self._batch_size = max(1, int(size))
        self._queue = []

    def sample_relative(self, study, trial, search_space) -> dict[str, Any]:
        if not _BATCHED or self._constant_liar or self._group or not search_space:
            return super().sample_relative(study, trial, search_space)
        completed = study._get_trials(deepcopy=False, states=(TrialState.COMPLETE, TrialState.PRUNED),
                                      use_cache=True)
        if len(completed) < self._n_startup_trials:
            return {}
        if not self._queue:
            self._queue = self._propose(study, completed, search_space, self._batch_size)
        return self._queue.pop(0)

    def _propose(self, study, trials, search_space, size: int) -> list[dict[str, Any]]:
        """`size` proposals, each the largest l(x)/g(x) of its own `n_ei_candidates` draws from l(x)."""
        gamma = self._gamma or default_gamma
        below, above = _split_trials(study, trials, gamma(len(trials)))
        mpe_below = self._build_parzen_estimator(study, search_space, below, handle_below=True)
        mpe_above = self._build_parzen_estimator(study, search_space, above, handle_below=False)
        n = self._n_ei_candidates
        samples = mpe_below.sample(self._rng.rng, n * size)
        score = self._compute_acquisition_func(samples, mpe_below, mpe_above).reshape(size, n)
        best = np.arange(size) * n + np.argmax(score, axis=1)
        return [{name: dist.to_external_repr(samples[name][i].item()) for name, dist in search_space.items()}
                for i in best]
