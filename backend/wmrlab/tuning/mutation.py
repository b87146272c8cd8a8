"""Mutation operators for bounded continuous genes.

Two choices, set by the spec's `[mutation]` table:

- `type = "gaussian"` (default): each gene of an offspring mutates with `probability` (default 1/n for n
  free genes, at least one gene per offspring) by a normal step of standard deviation
  σ_g = sigma · (hi_g − lo_g), clipped to [lo_g, hi_g]. With `shrink` = s > 0 the step narrows linearly over
  the run, σ_g(k) = σ_g · (1 − s · k / K) at generation k of K, as MATLAB's `mutationgaussian` does. Steps
  are relative to each gene's range, so a gene in [0, 1] and one in [0, 100] move alike, and late
  generations refine around good gains instead of jumping anywhere.
- `type = "pygad_random"`: pygad 3.9's own random mutation with the genes' `gene_space`: a mutated gene is
  re-drawn uniformly over its whole range [lo, hi]; `probability` per gene if given, else pygad's default of
  10 % of the genes (at least one). It explores but cannot refine late in a run.

Genes with lo == hi are fixed and never mutate.
"""

from __future__ import annotations

import numpy as np


class GaussianMutation:
    """Bounded Gaussian mutation scaled to each gene's range; the random generator is passed in."""

    def __init__(self, low: np.ndarray, high: np.ndarray, sigma: float, probability: float | None,
                 shrink: float, generations: int, rng: np.random.Generator):
        self.low = np.asarray(low, dtype=float)
        self.high = np.asarray(high, dtype=float)
        self.free = self.high > self.low
        self.sigma = sigma
        self.probability = probability
        self.shrink = shrink
        self.generations = max(generations, 1)
        self.rng = rng

    def scale(self, generation: int) -> np.ndarray:
        """σ_g at `generation` (0 while producing the first offspring)."""
        factor = 1.0 - self.shrink * min(generation, self.generations) / self.generations
        return self.sigma * factor * (self.high - self.low)

    def mutate(self, offspring: np.ndarray, generation: int) -> np.ndarray:
        out = np.array(offspring, dtype=float, copy=True)
        n_free = int(self.free.sum())
        if n_free == 0 or out.shape[0] == 0:
            return out
        probability = self.probability if self.probability is not None else 1.0 / n_free
        chosen = (self.rng.random(out.shape) < probability) & self.free
        if self.probability is None:
            # At least one free gene per offspring.
            free_index = np.flatnonzero(self.free)
            forced = free_index[self.rng.integers(0, n_free, size=out.shape[0])]
            chosen[np.arange(out.shape[0]), forced] = True
        step = self.rng.standard_normal(out.shape) * self.scale(generation)
        mutated = np.clip(out + step, self.low, self.high)
        return np.where(chosen, mutated, out)

    def __call__(self, offspring: np.ndarray, ga_instance) -> np.ndarray:
        """pygad's custom `mutation_type` signature."""
        return self.mutate(offspring, ga_instance.generations_completed)
