"""The batch TPE sampler: one trial at a time it proposes exactly what optuna's own TPESampler proposes, and a
batch is proposed from one fit of the two Parzen estimators."""

from __future__ import annotations

import warnings

import numpy as np
import optuna
import pytest

from wmrlab.tuning.optimizers import tpe_batch
from wmrlab.tuning.optimizers.tpe_batch import BatchTPESampler

DISTRIBUTIONS = {f"x{i}": optuna.distributions.FloatDistribution(0.0, 1.0) for i in range(3)}
OPTIONS = {"seed": 5, "n_startup_trials": 10, "n_ei_candidates": 12, "multivariate": True, "constant_liar": False}


def _sphere(params: dict) -> float:
    return sum((params[name] - 0.3) ** 2 for name in DISTRIBUTIONS)


def _run(sampler, batches: int, size: int) -> list[dict]:
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    study = optuna.create_study(sampler=sampler)
    asked = []
    for _ in range(batches):
        if isinstance(sampler, BatchTPESampler):
            sampler.next_batch(size)
        trials = [study.ask(DISTRIBUTIONS) for _ in range(size)]
        for trial in trials:
            study.tell(trial, _sphere(trial.params))
            asked.append(dict(trial.params))
    return asked


def test_one_trial_at_a_time_it_proposes_what_optunas_tpe_proposes():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # multivariate is experimental
        ours = _run(BatchTPESampler(**OPTIONS), batches=40, size=1)
        theirs = _run(optuna.samplers.TPESampler(**OPTIONS), batches=40, size=1)
    assert ours == theirs


class _Counting(BatchTPESampler):
    fits = 0

    def _build_parzen_estimator(self, *args, **kwargs):
        self.fits += 1
        return super()._build_parzen_estimator(*args, **kwargs)


@pytest.mark.skipif(not tpe_batch._BATCHED, reason="this optuna's TPE internals differ: it samples as optuna does")
def test_a_batch_is_proposed_from_one_fit_and_spreads_out():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        sampler = _Counting(**OPTIONS)
        asked = _run(sampler, batches=4, size=10)
    assert sampler.fits == 2 * 3  # below and above, once for each batch after the 10 random start-up trials
    batch = np.array([[p[name] for name in DISTRIBUTIONS] for p in asked[-10:]])
    assert len(np.unique(batch.round(12), axis=0)) == 10  # every trial the best of its own candidates
    random_start = np.mean([_sphere(p) for p in asked[:10]])
    assert np.mean([_sphere(p) for p in asked[-10:]]) < random_start / 2  # proposals gather near the minimum


@pytest.mark.parametrize("options", [{"constant_liar": True}, {"multivariate": False}])
def test_settings_it_does_not_batch_fall_back_to_optunas_own_sampling(options):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        ours = _run(BatchTPESampler(**{**OPTIONS, **options}), batches=15, size=1)
        theirs = _run(optuna.samplers.TPESampler(**{**OPTIONS, **options}), batches=15, size=1)
    assert ours == theirs
