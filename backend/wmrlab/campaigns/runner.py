"""Running a campaign: its samples expanded, every controller on every sample through the core's ensemble
path, in chunks with progress and cancellation between them.

A chunk is a block of consecutive samples, each with every controller; its size aims at about half a second
of simulation on two cores, so progress is smooth and a cancel request takes effect quickly. The order of the
chunks changes nothing: each simulation is independent of the others.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from wmrlab.campaigns.expansion import SampleSet, expand
from wmrlab.campaigns.quantities import apply_to_setup
from wmrlab.campaigns.result import CampaignResult
from wmrlab.campaigns.result_arrays import REALISTIC_NAMES, ResultArrays
from wmrlab.campaigns.spec import CampaignSpec
from wmrlab.core.ensemble import simulate_ensemble
from wmrlab.core.kernel import N_METRICS

STEPS_PER_CHUNK = 4_000_000  # simulated RK4 steps per chunk
MIN_CHUNK, MAX_CHUNK = 16, 8192  # simulations per chunk
CHUNK_SECONDS = 0.5  # a chunk's time aimed at (between two polls of should_stop), whatever the machine's speed

Progress = Callable[[int, int, float], None]


@dataclass(frozen=True)
class CampaignProgress:
    """How far a stopped run got: its seed, the samples done (every controller on each), their metrics
    (controllers, samples, columns) and its seconds; `resume=` of `run_campaign` goes on after them."""

    seed: int
    samples: int
    elapsed: float
    metrics: np.ndarray

    @classmethod
    def of(cls, result: CampaignResult) -> CampaignProgress:
        return cls(seed=result.seed, samples=result.arrays.samples, elapsed=result.elapsed,
                   metrics=result.arrays.metrics)


def chunk_size(spec: CampaignSpec) -> int:
    """Simulations per chunk for this horizon."""
    return int(np.clip(STEPS_PER_CHUNK // (spec.steps + 1), MIN_CHUNK, MAX_CHUNK))


def fresh_seed() -> int:
    return int(np.random.SeedSequence().entropy % 2**32)


def run_campaign(spec: CampaignSpec, on_progress: Progress | None = None,
                 should_stop: Callable[[], bool] | None = None, chunk: int | None = None,
                 resume: CampaignProgress | None = None) -> CampaignResult:
    """Evaluate every controller of `spec` on every sample.

    `on_progress(done, total, elapsed)` follows each chunk (simulations done, of total, seconds);
    `should_stop()` is polled before each chunk after the first and cancels the run when it returns True.
    Without `chunk`, chunks are sized to take about CHUNK_SECONDS each, so a cancel is seen that soon.
    `resume`, the progress of a stopped run of this spec, goes on after its samples with its seed.
    """
    start = time.monotonic() - (resume.elapsed if resume is not None else 0.0)
    seed = resume.seed if resume is not None else spec.seed if spec.seed is not None else fresh_seed()
    samples = expand(spec, seed)
    setups = [c.scenario.to_setup() for c in spec.controllers]
    n, c = len(samples), len(setups)
    total = n * c
    per_chunk = target = max(1, (chunk or chunk_size(spec)) // c)
    if chunk is None:  # the first chunk, which may load the compiled loops too, is a short one
        per_chunk = max(1, target // 4)
    metrics = np.full((c, n, len(REALISTIC_NAMES)), np.nan)  # the realism columns stay NaN without the layers
    done_samples, stopped_by = 0, "completed"
    if resume is not None:
        done_samples = resume.samples
        metrics[:, :done_samples, :resume.metrics.shape[2]] = resume.metrics
    while done_samples < n:
        if done_samples and should_stop is not None and should_stop():
            stopped_by = "cancelled"
            break
        block = range(done_samples, min(done_samples + per_chunk, n))
        batch = [apply_to_setup(base, samples.parameters(i)) for base in setups for i in block]
        began = time.monotonic()
        values = simulate_ensemble(batch).values
        if chunk is None:  # about CHUNK_SECONDS a chunk on this machine, at most `target` samples
            per_chunk = int(np.clip(len(block) * CHUNK_SECONDS / max(time.monotonic() - began, 1e-6), 1, target))
        metrics[:, block.start:block.stop, :values.shape[1]] = values.reshape(c, len(block), values.shape[1])
        done_samples = block.stop
        if on_progress is not None:
            on_progress(done_samples * c, total, time.monotonic() - start)
    arrays = _arrays(spec, samples, metrics, done_samples)
    return CampaignResult(spec=spec, arrays=arrays, seed=seed, stopped_by=stopped_by, evaluations=done_samples * c,
                          elapsed=time.monotonic() - start)


def _arrays(spec: CampaignSpec, samples: SampleSet, metrics: np.ndarray, done: int) -> ResultArrays:
    if np.isnan(metrics[:, :done, N_METRICS:]).all():  # no sample had the layers: the thesis's layout
        metrics = metrics[:, :, :N_METRICS]
    return ResultArrays(
        labels=tuple(e.label for e in spec.controllers), controllers=tuple(e.controller for e in spec.controllers),
        names=samples.names, parameters=samples.values[:done], grid_names=samples.grid_names,
        grid_values=samples.grid_values, grid_index=samples.grid_index[:done], draw=samples.draw[:done],
        metrics=metrics[:, :done],
    )
