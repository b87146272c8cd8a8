"""A benchmark specification: which controllers, tuned by which optimizers, on which scenarios, at which
budget, over how many seeds. Written as TOML or JSON (see `experiments/benchmarks/`):

    name = "fair benchmark"
    controllers = ["bsc_pid", "bsc_npid"]   # default: every controller compiled into the loop (not NMPC)
    scenarios = ["linear-origin", "eight-p1_2_90+disturbance"]   # default: the whole suite (`suite.py`)
                                  # also "suite:machine", "preset:NAME", inline tables with a name and, on
                                  # the command line, scenario files (`scenario_sources.py`)
    optimizers = ["ga", "de", "cmaes", "tpe", "random"]          # names, or tables as a tuning spec's [optimizer]
    budget = 900                  # simulations per tuning, the same for every optimizer (30 × 30, Table 4.1)
    population = 30               # every optimizer's batch
    seeds = 10                    # tunings per controller × scenario × optimizer, seeds first_seed, first_seed + 1, …
    first_seed = 1
    objective = "itae"
    alpha = 0.05                  # significance level of the tests (after Holm's correction)
    pareto = "control_energy"     # also one NSGA-II front per controller × scenario: the objective against
                                  # control_energy or peak_torque, at the same budget (default: none)

Every cell (controller × scenario × optimizer × seed) is one tuning spec (`cell_spec`), validated up front.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, ValidationError, model_validator

from wmrlab.errors import SpecError, WmrlabError
from wmrlab.benchmark.controllers import default_controllers, registered_controllers
from wmrlab.benchmark.scenario_sources import name_problem, scenario_document, split_entries
from wmrlab.benchmark.suite import suite_names
from wmrlab.scenario.errors import SpecValidationError, describe_errors, field_error
from wmrlab.tuning.optimizer_spec import OPTIMIZERS, NSGA2Settings, OptimizerSettings, optimizer_table
from wmrlab.tuning.spec import Objective, TuningSpec

MAX_CELLS = 100_000
PARETO = "nsga2"  # the optimizer of the Pareto cells
MAX_SEEDS = 1_000


class BenchmarkSpec(BaseModel):
    """A validated benchmark; `BenchmarkSpec.parse` fills the defaults and checks every cell's tuning spec."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True, strict=True)

    name: str | None = Field(None, max_length=200)
    controllers: list[str] = Field(default_factory=lambda: list(default_controllers()), min_length=1)
    scenarios: list[str] = Field(default_factory=lambda: list(suite_names()), min_length=1)
    scenario_tables: dict[str, dict] = Field(default_factory=dict, description=(
        "The inline scenarios by name, as `parse` takes them out of `scenarios` (written there, not here)"))
    optimizers: list[Annotated[OptimizerSettings, BeforeValidator(optimizer_table)]] = Field(
        default_factory=lambda: [optimizer_table(name) for name in OPTIMIZERS], min_length=1, validate_default=True)
    budget: int = Field(900, ge=1, le=1_000_000)
    population: int = Field(30, ge=5, le=10_000)
    seeds: int = Field(10, ge=1, le=MAX_SEEDS)
    first_seed: int = Field(1, ge=0, le=2**32 - 1 - MAX_SEEDS)
    objective: Objective = "itae"
    alpha: float = Field(0.05, gt=0, lt=1)
    pareto: Literal["control_energy", "peak_torque"] | None = None

    @model_validator(mode="after")
    def _check(self):
        known = registered_controllers()
        for i, name in enumerate(self.controllers):
            if name not in known:
                raise field_error(f"controllers.{i}", name, f"allowed: {', '.join(known)}")
        for field, values in (("controllers", self.controllers), ("scenarios", self.scenarios),
                              ("optimizers", self.optimizer_names)):
            if len(set(values)) != len(values):
                raise field_error(field, values, "each at most once")
        for i, name in enumerate(self.scenarios):
            problem = name_problem(name, self.scenario_tables)
            if problem:
                raise field_error(f"scenarios.{i}", name, problem)
        unused = sorted(set(self.scenario_tables) - set(self.scenarios))
        if unused:
            raise field_error("scenario_tables", unused, "every inline scenario must be one of `scenarios`")
        for i, optimizer in enumerate(self.optimizers):
            if optimizer.type not in OPTIMIZERS:
                raise field_error(f"optimizers.{i}", optimizer.type,
                                  f"a single-objective optimizer: {', '.join(OPTIMIZERS)}")
        if self.cell_count > MAX_CELLS:
            raise field_error("seeds", self.seeds, f"{self.cell_count:,} tunings exceed {MAX_CELLS:,}")
        return self

    @classmethod
    def parse(cls, data: dict) -> BenchmarkSpec:
        """Validate a benchmark document; raise SpecValidationError naming every bad field."""
        if not isinstance(data, dict):
            raise SpecValidationError([{"field": "body", "value": type(data).__name__,
                                        "message": "expected an object"}])
        data = dict(data)
        if isinstance(data.get("scenarios"), list):
            tables = data.get("scenario_tables")
            tables = tables if isinstance(tables, dict) else None
            names, tables, errors = split_entries(data["scenarios"], tables)
            if errors:
                raise SpecValidationError(errors)
            data["scenarios"] = names
            if tables:
                data["scenario_tables"] = tables
        try:
            spec = cls.model_validate(data)
        except ValidationError as exc:
            raise SpecValidationError(describe_errors(exc)) from None
        for i, scenario in enumerate(spec.scenarios):  # every scenario as the first controller's tuning
            try:
                spec.cell_spec(spec.controllers[0], scenario, spec.optimizer_names[0], spec.first_seed)
            except SpecValidationError as exc:
                errors = [{**e, "field": _scenario_field(i, e["field"])} for e in exc.errors]
                raise SpecValidationError(errors) from None
        for optimizer in spec.optimizers:  # each optimizer's settings against the shared budget and batch
            for controller in spec.controllers:
                try:
                    spec.cell_spec(controller, spec.scenarios[0], optimizer.type, spec.first_seed)
                except SpecValidationError as exc:
                    raise SpecValidationError([{**e, "field": f"optimizers.{e['field']}"} for e in exc.errors]) \
                        from None
        return spec

    @property
    def optimizer_names(self) -> list[str]:
        return [o.type for o in self.optimizers]

    @property
    def seed_values(self) -> list[int]:
        return list(range(self.first_seed, self.first_seed + self.seeds))

    @property
    def cell_count(self) -> int:
        fronts = len(self.controllers) * len(self.scenarios) if self.pareto else 0
        return len(self.controllers) * len(self.scenarios) * len(self.optimizers) * self.seeds + fronts

    def cells(self) -> list[tuple[str, str, str, int]]:
        """Every (controller, scenario, optimizer, seed), seeds innermost, in a fixed order; then, with
        `pareto`, one NSGA-II cell per controller × scenario (optimizer "nsga2", the first seed)."""
        cells = [(c, s, o, seed) for c in self.controllers for s in self.scenarios for o in self.optimizer_names
                 for seed in self.seed_values]
        if self.pareto:
            cells += [(c, s, PARETO, self.first_seed) for c in self.controllers for s in self.scenarios]
        return cells

    def cell_spec(self, controller: str, scenario: str, optimizer: str, seed: int) -> TuningSpec:
        """The tuning of one cell: the benchmark's objective, batch, budget and seed."""
        if optimizer == PARETO:
            settings = NSGA2Settings(type=PARETO, against=self.pareto)
        else:
            settings = next(o for o in self.optimizers if o.type == optimizer)
        document = self.scenario_document(scenario)
        return TuningSpec.parse({"controller": controller, "objective": self.objective,
                                 "population": self.population, "budget": self.budget, "seed": seed,
                                 "optimizer": settings.model_dump(), "scenario": document})

    def scenario_document(self, scenario: str) -> dict:
        """The scenario document of one of `scenarios` (a suite's, a preset's or an inline one)."""
        try:
            return scenario_document(scenario, self.scenario_tables)
        except SpecError as exc:
            raise WmrlabError(str(exc)) from None

    def normalised(self) -> dict:
        """The spec as JSON values, inline scenarios included (none: no `scenario_tables`, as before them)."""
        return self.model_dump(mode="json", exclude=set() if self.scenario_tables else {"scenario_tables"})


def _scenario_field(index: int, field: str) -> str:
    """A cell's tuning error (`scenario.dt`) as the benchmark's field (`scenarios.2.dt`)."""
    head, _, rest = field.partition(".")
    if head in ("scenario", "scenarios"):
        return f"scenarios.{index}" + (f".{rest}" if rest and head == "scenario" else "")
    return f"scenarios.{index}.{field}"
