"""The `optimizer` of a tuning spec and its settings: `optimizer = "de"`, or a table naming it by `type`.

    optimizer = "cmaes"           # ga (default) | de | cmaes | tpe | random
    budget = 900                  # simulations (gain sets evaluated) for the whole run, the same for all

    [optimizer]                   # the table form, with the optimizer's own settings
    type = "de"
    strategy = "best1bin"

`population` is every optimizer's batch: the GA's population, DE's population, CMA-ES's λ, the number of
TPE trials asked at once, random search's draws per batch. The GA's own settings (`selection`,
`crossover`, `parents_mating`, `elitism`, `[mutation]`) stay at the top level, as before; NSGA-II
(`type = "nsga2"`, `against = "control_energy" | "peak_torque"`) shares them but for `selection`.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field

OPTIMIZERS = ("ga", "de", "cmaes", "tpe", "random")  # single-objective
MULTI_OBJECTIVE = ("nsga2",)
# The second objective of a Pareto front against the spec's `objective`: metrics of `wmrlab.core.metrics`.
SECOND_OBJECTIVES = ("control_energy", "peak_torque")


class _Settings(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True, strict=True)


class GASettings(_Settings):
    """pygad's GA; its settings are the spec's top-level `selection`, `crossover`, `[mutation]`, … ."""

    type: Literal["ga"] = "ga"


class DESettings(_Settings):
    """SciPy's `differential_evolution`, the population evaluated as one batch per generation."""

    type: Literal["de"]
    strategy: Literal["best1bin", "best1exp", "rand1bin", "rand1exp", "rand2bin", "rand2exp",
                      "randtobest1bin", "randtobest1exp", "currenttobest1bin", "currenttobest1exp",
                      "best2bin", "best2exp"] = "best1bin"
    mutation: float = Field(0.5, gt=0, lt=2)          # F, the differential weight
    dither: float = Field(0.5, ge=0, lt=2)            # F drawn from [mutation, mutation + dither] per generation
    recombination: float = Field(0.7, ge=0, le=1)     # CR
    init: Literal["latinhypercube", "sobol", "halton", "random"] = "latinhypercube"


class CMAESSettings(_Settings):
    """CMA-ES (`cma`) on the bounds scaled to [0, 1]; restarted from a new point when it converges."""

    type: Literal["cmaes"]
    sigma0: float = Field(0.3, gt=0, le=1)            # initial step as a fraction of each gain's range


class TPESettings(_Settings):
    """optuna's Tree-structured Parzen Estimator, `population` trials proposed at a time from one model."""

    type: Literal["tpe"]
    startup_trials: int = Field(30, ge=1, le=100_000)  # random trials before the model takes over
    multivariate: bool = True
    candidates: int = Field(24, ge=1, le=10_000)     # draws from l(x) per trial (optuna's n_ei_candidates)


class RandomSettings(_Settings):
    """Independent uniform draws within the bounds: the floor every optimizer must beat."""

    type: Literal["random"]


class NSGA2Settings(_Settings):
    """pygad's NSGA-II (Deb et al. 2002): the Pareto front of the spec's `objective` against `against`, with
    the GA's crossover, mutation, elitism and population; `selection` is NSGA-II's own."""

    type: Literal["nsga2"]
    against: Literal["control_energy", "peak_torque"] = "control_energy"


OptimizerSettings = Annotated[GASettings | DESettings | CMAESSettings | TPESettings | RandomSettings | NSGA2Settings,
                              Field(discriminator="type")]


def optimizer_table(raw):
    """`optimizer = "de"` as the table {"type": "de"}; a table passes unchanged."""
    return {"type": raw} if isinstance(raw, str) else raw
