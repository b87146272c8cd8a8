"""From a campaign spec to its samples: the grid's points × the random draws, deterministic in the seed.

Sample k = g · draws + d is grid point g (C order over the grid axes, the last fastest) with draw d; the
draws come from one numpy Generator seeded with the campaign's seed, one quantity after the other in the
fixed order of `quantities.ORDER`, so the same spec and seed give the same samples on every machine.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from wmrlab.campaigns.quantities import base_value
from wmrlab.campaigns.spec import CampaignSpec


@dataclass(frozen=True)
class SampleSet:
    """names: the varied quantities; values (n, len(names)); grid_index (n, len(grid_names)); draw (n,)."""

    names: tuple[str, ...]
    values: np.ndarray
    grid_names: tuple[str, ...]
    grid_values: tuple[tuple[float, ...], ...]
    grid_index: np.ndarray
    draw: np.ndarray

    def __len__(self) -> int:
        return self.values.shape[0]

    def parameters(self, index: int) -> dict[str, float]:
        return {name: float(v) for name, v in zip(self.names, self.values[index])}

    @property
    def grid_shape(self) -> tuple[int, ...]:
        return tuple(len(v) for v in self.grid_values)


def layout(spec: CampaignSpec) -> dict:
    """Labels, controllers, varied quantities and grid axes of `spec`, without drawing a sample."""
    scenario = spec.base.normalised()
    grid = spec.vary.grid_axes()
    return {"labels": [c.label for c in spec.controllers], "controllers": [c.controller for c in spec.controllers],
            "names": list(spec.vary.axes()), "grid_names": list(grid),
            "grid_values": [[float(x) for x in axis.grid_values(base_value(name, scenario))]
                            for name, axis in grid.items()]}


def expand(spec: CampaignSpec, seed: int) -> SampleSet:
    """Every sample of `spec`, its random quantities drawn from `seed`."""
    scenario = spec.base.normalised()
    grid = spec.vary.grid_axes()
    random = spec.vary.random_axes()
    axes_values = [axis.grid_values(base_value(name, scenario)) for name, axis in grid.items()]
    shape = tuple(len(v) for v in axes_values)
    points = int(np.prod(shape)) if shape else 1
    draws = spec.samples
    index = np.array(np.unravel_index(np.arange(points), shape)).T if shape else np.zeros((1, 0), dtype=int)
    rng = np.random.default_rng(seed)
    drawn = [axis.draw(rng, draws, base_value(name, scenario)) for name, axis in random.items()]
    grid_index = np.repeat(index, draws, axis=0)
    draw = np.tile(np.arange(draws), points)
    columns = {name: values[grid_index[:, i]] for i, (name, values) in enumerate(zip(grid, axes_values))}
    columns.update({name: values[draw] for name, values in zip(random, drawn)})
    names = tuple(n for n in spec.vary.axes() if n in columns)
    values = np.column_stack([columns[n] for n in names]) if names else np.zeros((points * draws, 0))
    return SampleSet(names=names, values=values, grid_names=tuple(grid),
                     grid_values=tuple(tuple(float(x) for x in v) for v in axes_values),
                     grid_index=grid_index.astype(np.int64), draw=draw.astype(np.int64))
