"""A tuning specification: which controller's gains to tune, on which scenarios, against which objective.

Written as JSON or TOML (see `experiments/tuning/`):

    controller = "bsc_npid"
    objective = "itae"            # itae | iae | ise | rms_epose
    population = 30               # Table 4.1
    generations = 30              # Table 4.1
    seed = 1                      # omitted: drawn afresh and reported in the result
    selection = "tournament"      # pygad parent selection: sss | rws | sus | rank | random | tournament
    crossover = "uniform"         # uniform | scattered | single_point | two_points
    parents_mating = 15           # default: half the population
    elitism = 2                   # best individuals kept unchanged (default 2)
    [scenario]                    # inline, or `scenario = "path/relative/to/this/file.toml"`
    duration = 5.0
    [bounds]                      # per gain [lo, hi]; missing gains take Table 4.1's bounds; lo == hi fixes
    kx = [0, 100]                 # a gain at that value
    [mutation]                    # see wmrlab.tuning.mutation
    type = "gaussian"             # or "pygad_random"
    sigma = 0.1                   # step σ as a fraction of each gene's range
    shrink = 0.0                  # σ narrows linearly by this fraction over the run
    optimizer = "ga"              # ga | de | cmaes | tpe | random, or a table: see wmrlab.tuning.optimizer_spec
    budget = 900                  # simulations (gain sets evaluated) for the run; required but for the GA
    [constraints]                 # penalties for the machine: see wmrlab.tuning.constraints
    peak_current = 3.5
    [validate]                    # re-simulate the best distinct gain sets in MuJoCo: see
    engine = "mujoco"             # wmrlab.tuning.validate_spec (not part of the content hash)
    top = 10
    [stop]
    target = 0.05                 # stop once the best objective is <= target
    stall_generations = 10        # ... or has not improved for this many generations
    time_budget = 60              # ... or after this many seconds

Several scenarios make a robust objective, their weighted sum:

    [[scenarios]]
    scenario = "../thesis/linear-origin-bsc_npid.toml"
    weight = 1.0
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Annotated, Literal

from pydantic import (BaseModel, BeforeValidator, ConfigDict, Field, Strict, ValidationError, ValidationInfo,
                      model_validator)

from wmrlab import MODEL_VERSION
from wmrlab.core import controllers
from wmrlab.core.gains import gain_names
from wmrlab.errors import WmrlabError
from wmrlab.scenario.controller_name import ControllerName
from wmrlab.scenario.errors import SpecValidationError, describe_errors, field_error
from wmrlab.scenario.loading import load_document
from wmrlab.scenario.presets import is_preset
from wmrlab.scenario.schema import MAX_GAIN, ScenarioSpec
from wmrlab.tuning.bounds import default_bounds
from wmrlab.tuning.constraints import REALISM_ONLY, ConstraintsSpec
from wmrlab.tuning.optimizer_spec import GASettings, OptimizerSettings, optimizer_table
from wmrlab.tuning.validate_spec import ValidateSpec

# Simulated RK4 steps one tuning may cost: population × (generations + 1) × Σ steps of its scenarios.
# About a quarter of an hour on two cores. The default budget of `parse`, and of the service
# (`WMRLAB_MAX_TUNING_WORK`, which sets it there).
MAX_WORK = 10_000_000_000
MAX_SCENARIOS = 50
MAX_BUDGET = 10_000_000
# Settings of the GA alone: an error with any other optimizer.
_GA_FIELDS = ("parents_mating", "elitism", "selection", "crossover", "mutation")

Objective = Literal["itae", "iae", "ise", "rms_epose"]
# Numbers are strict (no strings, no booleans); a [lo, hi] pair may be written as a list (JSON, TOML).
Bounds = Annotated[tuple[float, float], Strict(False)]


class MutationSpec(BaseModel):
    """`gaussian` (default): bounded Gaussian steps scaled to each gene's range; `pygad_random`: pygad's own."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True, strict=True)

    type: Literal["gaussian", "pygad_random"] = "gaussian"
    sigma: float = Field(0.1, gt=0, le=1)
    probability: float | None = Field(None, gt=0, le=1)
    shrink: float = Field(0.0, ge=0, le=1)

    @model_validator(mode="after")
    def _only_gaussian_options(self):
        if self.type == "pygad_random":
            for name in ("sigma", "shrink"):
                if name in self.model_fields_set:
                    raise field_error(name, getattr(self, name), "applies to type = \"gaussian\" only")
        return self


class StopSpec(BaseModel):
    """Stop criteria besides the generation count; the first one met ends the run."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True, strict=True)

    generations: int | None = Field(None, ge=1, le=10_000)
    target: float | None = Field(None, ge=0)
    stall_generations: int | None = Field(None, ge=1, le=10_000)
    time_budget: float | None = Field(None, gt=0, le=86_400)


class _Settings(BaseModel):
    """Everything of a tuning spec but its scenarios, which `TuningSpec.parse` resolves first."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True, strict=True)

    controller: ControllerName
    name: str | None = Field(None, max_length=200)
    objective: Objective = "itae"
    population: int = Field(30, ge=2, le=10_000)
    generations: int = Field(30, ge=1, le=10_000)
    parents_mating: int | None = Field(None, ge=2)
    elitism: int | None = Field(None, ge=0)
    selection: Literal["sss", "rws", "sus", "rank", "random", "tournament"] = "tournament"
    crossover: Literal["uniform", "scattered", "single_point", "two_points"] = "uniform"
    bounds: dict[str, Bounds] = Field(default_factory=dict)
    mutation: MutationSpec = Field(default_factory=MutationSpec)
    seed: int | None = Field(None, ge=0, le=2**32 - 1)
    stop: StopSpec = Field(default_factory=StopSpec)
    optimizer: Annotated[OptimizerSettings, BeforeValidator(optimizer_table)] = Field(default_factory=GASettings)
    budget: int | None = Field(None, ge=1, le=MAX_BUDGET)
    constraints: ConstraintsSpec | None = None
    validate_in: ValidateSpec | None = Field(None, alias="validate")

    @model_validator(mode="after")
    def _check(self):
        kind = self.optimizer.type
        if kind != "ga":
            for name in _GA_FIELDS if kind != "nsga2" else ("selection",):
                if name in self.model_fields_set:
                    raise field_error(name, getattr(self, name) if name != "mutation" else self.mutation.model_dump(),
                                      f"a setting of optimizer = \"ga\" only, not of \"{kind}\"")
        allowed = gain_names(self.controller)
        for name, (lo, hi) in self.bounds.items():
            if name not in allowed:
                raise field_error(f"bounds.{name}", [lo, hi],
                                  f"unknown gain for {self.controller}; allowed: {', '.join(allowed)}")
            if not 0 <= lo <= hi <= MAX_GAIN:
                raise field_error(f"bounds.{name}", [lo, hi], f"allowed: 0 <= lo <= hi <= {MAX_GAIN:g}")
        if self.parents_mating is not None and self.parents_mating > self.population:
            raise field_error("parents_mating", self.parents_mating,
                              f"allowed: 2 <= parents_mating <= population ({self.population})")
        if self.elitism is not None and self.elitism >= self.population:
            raise field_error("elitism", self.elitism,
                              f"allowed: 0 <= elitism < population ({self.population})")
        stop_generations = self.stop.generations
        if stop_generations is not None and "generations" in self.model_fields_set \
                and stop_generations != self.generations:
            raise field_error("stop.generations", stop_generations,
                              f"contradicts generations = {self.generations}; give one of them")
        return self


class TuningSpec(_Settings):
    """A validated tuning specification; build it with `TuningSpec.parse`.

    `scenarios` holds every scenario with its weight, each with `controller` set to the tuned controller.
    """

    scenarios: list[tuple[ScenarioSpec, float]] = Field(min_length=1, max_length=MAX_SCENARIOS)

    @model_validator(mode="after")
    def _within_budget(self, info: ValidationInfo):
        budget = (info.context or {}).get("max_work", MAX_WORK)
        work = self.work()
        if budget is not None and work > budget:
            field, value = ("budget", self.budget) if self.budget is not None else ("generations", self.generations)
            raise field_error(field, value,
                              f"population × (generations + 1) (or the budget) × steps of the scenarios = "
                              f"{work:,} simulated steps exceeds the budget of {int(budget):,}; use fewer "
                              "generations, a smaller population, a shorter horizon or a larger dt")
        constraints = self.constraints
        for name, needs in REALISM_ONLY.items():
            if constraints is not None and getattr(constraints, name) is not None:
                setups = [s.to_setup() for s, _ in self.scenarios]
                ok = all(s.actuator.is_motor for s in setups) if name == "peak_current" else \
                    all(s.realistic for s in setups)
                if not ok:
                    raise field_error(f"constraints.{name}", getattr(constraints, name),
                                      f"needs {needs} in every scenario")
        return self

    @classmethod
    def parse(cls, data: dict, base_dir: Path | None = None, max_work: float | None = MAX_WORK) -> TuningSpec:
        """Validate a tuning document; raise SpecValidationError naming every bad field.

        A scenario given as a path is read relative to `base_dir` (the spec file's directory); without
        `base_dir`, scenarios must be given inline. `max_work` is the budget of simulated steps (the service
        passes its `max_tuning_work`); None checks none (a spec that was admitted already, read by its job).
        """
        if not isinstance(data, dict):
            raise SpecValidationError([{"field": "body", "value": type(data).__name__,
                                        "message": "expected an object"}])
        settings = dict(data)
        entries = _scenario_entries(settings.pop("scenario", None), settings.pop("scenarios", None))
        controller = settings.get("controller")
        errors: list[dict] = []
        scenarios: list[tuple[ScenarioSpec, float]] = []
        if isinstance(entries, list):
            if controller in controllers.names():
                for field, raw, weight in entries:
                    try:
                        scenarios.append((_resolve_scenario(field, raw, controller, base_dir), weight))
                    except SpecValidationError as exc:
                        errors.extend(exc.errors)
        else:
            errors.append(entries)
        try:
            settings_model = _Settings.model_validate(settings)
        except ValidationError as exc:
            errors = describe_errors(exc) + errors
        if errors:
            raise SpecValidationError(errors)
        try:
            document = {**settings_model.model_dump(exclude_unset=True, by_alias=True), "scenarios": scenarios}
            return cls.model_validate(document, context={"max_work": max_work})
        except ValidationError as exc:
            raise SpecValidationError(describe_errors(exc)) from None

    @property
    def gene_names(self) -> tuple[str, ...]:
        return gain_names(self.controller)

    @property
    def total_generations(self) -> int:
        """The generation limit: `stop.generations` if given, else `generations`."""
        return self.stop.generations or self.generations

    @property
    def mating_parents(self) -> int:
        """`parents_mating`, by default half the population (at least 2)."""
        return self.parents_mating or max(2, self.population // 2)

    @property
    def elites(self) -> int:
        """`elitism`: the best individuals carried over unchanged, by default 2 (1 in a population of 2)."""
        return self.elitism if self.elitism is not None else min(2, self.population - 1)

    def full_bounds(self) -> dict[str, tuple[float, float]]:
        """[lo, hi] of every gain, Table 4.1's where the spec gives none."""
        bounds = default_bounds(self.controller)
        bounds.update({name: (float(lo), float(hi)) for name, (lo, hi) in self.bounds.items()})
        return bounds

    def work(self) -> int:
        """Upper bound of simulated RK4 steps: the budget (or population × (generations + 1)) × Σ scenario steps."""
        steps = sum(round(s.duration / s.dt) + 1 for s, _ in self.scenarios)
        return self.max_evaluations * steps

    @property
    def max_evaluations(self) -> int:
        """Gain sets the run may simulate: the budget, by default population × (generations + 1)."""
        return self.budget if self.budget is not None else self.population * (self.total_generations + 1)

    @property
    def simulation_budget(self) -> int | None:
        """The budget the runner enforces: `budget`; without one, population × (generations + 1) for every
        optimizer but the GA, which then stops at its generation limit (unchanged individuals cost nothing)."""
        if self.budget is None and self.optimizer.type == "ga":
            return None
        return self.max_evaluations

    def normalised(self) -> dict:
        """Every field explicit and every scenario inline: `TuningSpec.parse` of it gives this spec again."""
        data = self.model_dump(mode="json", exclude={"scenarios", "bounds"})
        if self.constraints is None:
            del data["constraints"]  # absent: a spec without them hashes as before they existed
        data.pop("validate_in")
        if self.validate_in is not None:
            data["validate"] = self.validate_in.model_dump(mode="json")
        data["bounds"] = {name: list(b) for name, b in self.full_bounds().items()}
        data["parents_mating"] = self.mating_parents
        data["elitism"] = self.elites
        data["generations"] = self.total_generations
        data["stop"] = {**data["stop"], "generations": None}
        data["scenarios"] = [{"scenario": s.normalised(), "weight": w} for s, w in self.scenarios]
        if self.optimizer.type == "ga":  # the GA without a budget normalises (and hashes) as before both existed
            data.pop("optimizer")
        else:
            for name in _GA_FIELDS if self.optimizer.type != "nsga2" else ("selection",):
                data.pop(name)
        if self.budget is None:
            data.pop("budget")
        return data

    def content_hash(self) -> str:
        """Hash of the normalised spec and the model version (names do not count)."""
        data = self.normalised()
        data.pop("name", None)
        data.pop("validate", None)  # what is checked afterwards, not what the tuning does
        for entry in data["scenarios"]:
            entry["scenario"].pop("name", None)
        blob = json.dumps({"tuning": data, "model": MODEL_VERSION}, sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(blob.encode()).hexdigest()


def _scenario_entries(scenario, scenarios) -> list[tuple[str, object, float]] | dict:
    """(field, raw scenario, weight) per scenario, or one error naming the field."""
    if scenario is not None and scenarios is not None:
        return {"field": "scenarios", "message": "give either `scenario` or `scenarios`, not both"}
    if scenario is not None:
        return [("scenario", scenario, 1.0)]
    if scenarios is None:
        return {"field": "scenario",
                "message": "required: `scenario` (a table or a path) or `scenarios` (a list of {scenario, weight})"}
    if not isinstance(scenarios, list) or not scenarios:
        return {"field": "scenarios", "value": scenarios,
                "message": "expected a non-empty list of {scenario, weight}"}
    if len(scenarios) > MAX_SCENARIOS:
        return {"field": "scenarios", "value": f"{len(scenarios)} entries",
                "message": f"allowed: at most {MAX_SCENARIOS} scenarios"}
    entries = []
    for i, entry in enumerate(scenarios):
        try:
            checked = _WeightedScenario.model_validate(entry)
        except ValidationError as exc:
            return describe_errors(exc, prefix=f"scenarios.{i}")[0]
        entries.append((f"scenarios.{i}.scenario", checked.scenario, checked.weight))
    return entries


class _WeightedScenario(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True, strict=True)

    scenario: dict | str
    weight: float = Field(1.0, gt=0, le=1e6)


def _resolve_scenario(field: str, raw: dict | str, controller: str, base_dir: Path | None) -> ScenarioSpec:
    """The scenario as a ScenarioSpec of `controller`; a path is read relative to `base_dir`."""
    if isinstance(raw, str):
        if base_dir is None and not is_preset(raw):
            raise SpecValidationError([{"field": field, "value": raw,
                                        "message": "scenario paths are not accepted here; give the scenario inline"}])
        try:
            raw = load_document(raw if is_preset(raw) else Path(base_dir) / raw)
        except WmrlabError as exc:
            raise SpecValidationError([{"field": field, "value": raw, "message": str(exc)}]) from None
    elif not isinstance(raw, dict):
        raise SpecValidationError([{"field": field, "value": raw, "message": "expected a table or a path"}])
    data = dict(raw)
    if data.get("controller", controller) != controller:
        # The scenario describes the situation; its gains belong to another controller.
        data.pop("gains", None)
    data["controller"] = controller
    return ScenarioSpec.parse(data, prefix=field)
