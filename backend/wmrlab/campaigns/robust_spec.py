"""The `[tuning]` table of a campaign: tune one controller's gains against the campaign itself.

    [tuning]
    controller = "bsc_npid"   # the entry to tune: its label, or its controller when that is unambiguous
    statistic = "mean"        # J(gains) = mean over the samples of the objective, or "worst": their maximum
    samples = 12              # campaign samples per evaluation: a fixed subset drawn with the campaign's seed
    objective = "itae"        # and every other key of a tuning spec (population, generations, seed, bounds,
    population = 20           # mutation, stop …, see wmrlab.tuning.spec); the scenario is the campaign's base
    generations = 15
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from wmrlab.campaigns.controllers import CampaignController
from wmrlab.scenario.errors import SpecValidationError, describe_errors
from wmrlab.tuning.spec import MAX_WORK, TuningSpec

_OWN_KEYS = ("controller", "statistic", "samples")
MAX_TUNING_SAMPLES = 1000


class _RobustSettings(BaseModel):
    model_config = ConfigDict(extra="ignore", allow_inf_nan=False, frozen=True, strict=True)

    controller: str | None = Field(None, min_length=1, max_length=60)
    statistic: Literal["mean", "worst"] = "mean"
    samples: int = Field(8, ge=1, le=MAX_TUNING_SAMPLES)


class RobustTuningSpec(BaseModel):
    """Which entry is tuned (`target`, a label), how samples combine, and the GA settings as a TuningSpec."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    target: str
    statistic: Literal["mean", "worst"]
    samples: int
    spec: TuningSpec

    def work(self, steps: int) -> int:
        """Upper bound of simulated RK4 steps: population × (generations + 1) × samples × (steps + 1)."""
        return self.spec.population * (self.spec.total_generations + 1) * self.samples * (steps + 1)

    def normalised(self) -> dict[str, Any]:
        data = self.spec.normalised()
        data.pop("scenarios", None)
        return {**data, "controller": self.target, "statistic": self.statistic, "samples": self.samples}


def parse_robust_tuning(raw: Any, base: dict, controllers: list[CampaignController]) -> RobustTuningSpec:
    """Validate a `[tuning]` table against the campaign's resolved controllers; errors name `tuning.…`."""
    if not isinstance(raw, dict):
        raise SpecValidationError([{"field": "tuning", "value": raw, "message": "expected a table"}])
    try:
        own = _RobustSettings.model_validate(raw)
    except ValidationError as exc:
        raise SpecValidationError(describe_errors(exc, prefix="tuning")) from None
    target = _target(own.controller, controllers)
    document = {k: v for k, v in raw.items() if k not in _OWN_KEYS}
    document.update({"controller": target.controller, "scenario": target.scenario.normalised()})
    try:
        spec = TuningSpec.parse(document)
    except SpecValidationError as exc:
        raise SpecValidationError([{**e, "field": f"tuning.{e['field']}"} for e in exc.errors]) from None
    robust = RobustTuningSpec(target=target.label, statistic=own.statistic, samples=own.samples, spec=spec)
    steps = round(base["duration"] / base["dt"])
    if robust.work(steps) > MAX_WORK:
        raise SpecValidationError([{
            "field": "tuning.generations", "value": spec.generations,
            "message": f"population × (generations + 1) × samples × steps = {robust.work(steps):,} simulated steps "
                       f"exceeds the tuning budget of {MAX_WORK:,}; use fewer samples, generations or a smaller "
                       "population"}])
    return robust


def _target(name: str | None, controllers: list[CampaignController]) -> CampaignController:
    labels = [c.label for c in controllers]
    if name is None:
        if len(controllers) == 1:
            return controllers[0]
        raise SpecValidationError([{"field": "tuning.controller", "message": "required: the label of the "
                                    f"controller to tune, one of {', '.join(labels)}"}])
    for entry in controllers:
        if entry.label == name:
            return entry
    matches = [c for c in controllers if c.controller == name]
    if len(matches) == 1:
        return matches[0]
    message = f"ambiguous: {len(matches)} entries use {name}; name one by its label" if matches else \
        f"no controller entry with this label or controller; allowed: {', '.join(labels)}"
    raise SpecValidationError([{"field": "tuning.controller", "value": name, "message": message}])
