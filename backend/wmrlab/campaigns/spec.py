"""A campaign specification: a base scenario, the controllers, and what varies — as a grid, random draws, or
random draws at every grid point. Written as JSON or TOML (see `experiments/campaigns/`):

    name = "Disturbance rejection on the linear reference"
    base = "../thesis/linear-origin-bsc_npid.toml"   # or an inline [base] scenario table
    samples = 1                   # random draws (at every grid point when there are grid axes)
    seed = 2022                   # of the draws; omitted: drawn afresh and reported
    metric = "rms_epose"          # the summary's metric: worst cases, per-point statistics
    worst_runs = 0                # worst samples per controller stored as full runs (service jobs)
    [[controllers]]               # default: the three controllers with the thesis's gains
    controller = "bsc"
    [vary.disturbance.amplitude]  # see wmrlab.campaigns.axes for the forms
    linspace = [0, 12, 25]
    [band]                        # see wmrlab.campaigns.band (1-D sweeps)
    relative = 1.1
    [tuning]                      # robust tuning, see wmrlab.campaigns.robust_spec

Grid axes expand as a cartesian product (the last quantity in `quantities.ORDER` fastest); the random draws
are the same at every grid point and for every controller (common random numbers), so differences between
points and controllers are theirs alone.
"""

from __future__ import annotations

import hashlib
import json
import math
from pathlib import Path
from typing import Any

from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from wmrlab import MODEL_VERSION
from wmrlab.campaigns.band import BandSpec, MetricName
from wmrlab.campaigns.controllers import (MAX_CONTROLLERS, CampaignController, ControllerEntry, TuningResolver,
                                          default_entries, resolve)
from wmrlab.campaigns.quantities import QUANTITIES, base_value
from wmrlab.campaigns.robust_spec import RobustTuningSpec, parse_robust_tuning
from wmrlab.campaigns.vary import VarySpec
from wmrlab.core import controllers as controller_registry
from wmrlab.errors import WmrlabError
from wmrlab.scenario.errors import SpecValidationError, describe_errors, field_error
from wmrlab.scenario.loading import load_document
from wmrlab.scenario.presets import is_preset
from wmrlab.scenario.schema import ScenarioSpec

# Simulated RK4 steps one campaign may cost: samples × controllers × (steps + 1). About ten minutes on 2 cores.
MAX_WORK = 5_000_000_000
MAX_EVALUATIONS = 300_000  # samples × controllers: rows of results
MAX_SAMPLES = 100_000  # random draws


class _Settings(BaseModel):
    """Everything of a campaign but its base scenario and controllers, which `CampaignSpec.parse` resolves."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True, strict=True)

    name: str | None = Field(None, max_length=200)
    description: str | None = Field(None, max_length=4000)
    vary: VarySpec
    samples: int = Field(1, ge=1, le=MAX_SAMPLES)
    seed: int | None = Field(None, ge=0, le=2**32 - 1)
    metric: MetricName = "rms_epose"
    band: BandSpec | None = None
    worst_runs: int = Field(0, ge=0, le=10)

    @model_validator(mode="after")
    def _draws_need_random_axes(self):
        if self.samples > 1 and not self.vary.random_axes():
            raise field_error("samples", self.samples,
                              "more than one sample needs a random quantity (uniform, normal, within_percent); "
                              "a grid is expanded by its axes")
        return self


class CampaignSpec(_Settings):
    """A validated campaign; build it with `CampaignSpec.parse`."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True)

    base: ScenarioSpec
    controllers: list[CampaignController] = Field(min_length=1, max_length=MAX_CONTROLLERS)
    tuning: RobustTuningSpec | None = None

    @model_validator(mode="after")
    def _check(self):
        scenario = self.base.normalised()
        for name, axis in self.vary.axes().items():
            quantity = QUANTITIES[name]
            field = f"vary.{name}.{axis.form}"
            base = base_value(name, scenario)
            if axis.relative and base is None:
                raise field_error(field, getattr(axis, axis.form),
                                  "the base scenario has no value to take a percentage of; give absolute values")
            low, high = axis.support(base)
            for value in (low, high):
                if not quantity.admits(value):
                    raise field_error(field, getattr(axis, axis.form),
                                      f"gives {value:g}; allowed: {quantity.allowed()}")
        self._check_inertia(scenario)
        if self.band is not None and len(self.vary.grid_axes()) != 1:
            raise field_error("band", self.band.model_dump(exclude_none=True),
                              "a band needs a 1-D sweep: exactly one grid quantity (values, linspace or percent)")
        labels = [c.label for c in self.controllers]
        for i, label in enumerate(labels):
            if labels.index(label) != i:
                raise field_error(f"controllers.{i}.label", label, "labels must be unique; give each entry a `label`")
        if self.evaluations > MAX_EVALUATIONS:
            raise field_error("samples", self.sample_count,
                              f"{self.sample_count:,} samples × {len(self.controllers)} controllers = "
                              f"{self.evaluations:,} simulations exceeds the budget of {MAX_EVALUATIONS:,}")
        if self.work() > MAX_WORK:
            raise field_error("samples", self.sample_count,
                              f"samples × controllers × steps = {self.work():,} simulated steps exceeds the budget "
                              f"of {MAX_WORK:,}; use fewer samples or grid values, a shorter horizon or a larger dt")
        return self

    def _check_inertia(self, scenario: dict) -> None:
        """Appendix A1: I − m_t d² > 0 for every plant the axes can give."""
        axes = self.vary.axes()
        if not any(n in axes for n in ("plant.mass", "plant.inertia", "plant.com_offset")):
            return

        def extremes(name: str) -> tuple[float, float]:
            base = base_value(name, scenario)
            return axes[name].support(base) if name in axes else (base, base)

        (_, mass), (inertia, _), (d_lo, d_hi) = (extremes(f"plant.{k}") for k in ("mass", "inertia", "com_offset"))
        worst = mass * max(d_lo * d_lo, d_hi * d_hi)
        if inertia <= worst:
            raise field_error("vary.plant.inertia", inertia,
                              f"the smallest inertia must exceed the largest mass·com_offset² = {worst:g} "
                              "(I − m_t d² must stay positive)")

    @classmethod
    def parse(cls, data: dict, base_dir: Path | None = None, tunings: TuningResolver | None = None) -> CampaignSpec:
        """Validate a campaign document; raise SpecValidationError naming every bad field.

        A base scenario or tuning result given as a path is read relative to `base_dir` (the spec file's
        directory); `tunings` resolves stored tunings named by id.
        """
        if not isinstance(data, dict):
            raise SpecValidationError([{"field": "body", "value": type(data).__name__,
                                        "message": "expected an object"}])
        settings = dict(data)
        raw_base = settings.pop("base", None)
        raw_controllers = settings.pop("controllers", None)
        raw_tuning = settings.pop("tuning", None)
        errors: list[dict] = []
        try:
            settings_model = _Settings.model_validate(settings)
        except ValidationError as exc:
            settings_model = None
            errors.extend(describe_errors(exc))
        base = None
        try:
            base = _base_scenario(raw_base, raw_controllers, base_dir)
        except SpecValidationError as exc:
            errors.extend(exc.errors)
        controllers: list[CampaignController] = []
        entries = _entries(raw_controllers, errors)
        if base is not None:
            for i, entry in enumerate(entries):
                try:
                    controllers.append(resolve(i, entry, base, base_dir, tunings))
                except SpecValidationError as exc:
                    errors.extend(exc.errors)
        tuning = None
        if raw_tuning is not None and base is not None and not errors:
            try:
                tuning = parse_robust_tuning(raw_tuning, base, controllers)
            except SpecValidationError as exc:
                errors.extend(exc.errors)
        if errors:
            raise SpecValidationError(errors)
        try:
            return cls.model_validate({**settings_model.model_dump(exclude_unset=True), "vary": settings_model.vary,
                                       "band": settings_model.band, "base": ScenarioSpec.parse(base),
                                       "controllers": controllers, "tuning": tuning})
        except ValidationError as exc:
            raise SpecValidationError(describe_errors(exc)) from None

    # -- size ---------------------------------------------------------------------------------------------
    @property
    def grid_shape(self) -> tuple[int, ...]:
        scenario = self.base.normalised()
        return tuple(len(axis.grid_values(base_value(name, scenario))) for name, axis in self.vary.grid_axes().items())

    @property
    def sample_count(self) -> int:
        """Grid points × random draws."""
        return math.prod(self.grid_shape) * self.samples

    @property
    def evaluations(self) -> int:
        return self.sample_count * len(self.controllers)

    @property
    def steps(self) -> int:
        return round(self.base.duration / self.base.dt)

    def work(self) -> int:
        """Simulated RK4 steps: samples × controllers × (steps + 1)."""
        return self.evaluations * (self.steps + 1)

    # -- identity -----------------------------------------------------------------------------------------
    def normalised(self) -> dict[str, Any]:
        """Every field explicit, the base inline and every gain given: `parse` of it gives this spec again."""
        data = self.model_dump(mode="json", exclude={"base", "controllers", "vary", "band", "tuning"})
        data["base"] = self.base.normalised()
        data["controllers"] = [c.normalised() for c in self.controllers]
        data["vary"] = self.vary.model_dump(mode="json", exclude_none=True)
        data["band"] = None if self.band is None else self.band.model_dump(mode="json", exclude_none=True)
        data["tuning"] = None if self.tuning is None else self.tuning.normalised()
        return {k: v for k, v in data.items() if v is not None}

    def content_hash(self) -> str:
        """Hash of the normalised campaign and the model version (names and descriptions do not count)."""
        data = self.normalised()
        for key in ("name", "description"):
            data.pop(key, None)
        data["base"].pop("name", None)
        blob = json.dumps({"campaign": data, "model": MODEL_VERSION}, sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(blob.encode()).hexdigest()

    def with_seed(self, seed: int) -> CampaignSpec:
        return self.model_copy(update={"seed": seed})

    def with_controller(self, label: str, scenario: ScenarioSpec) -> CampaignSpec:
        """This campaign with one more controller entry (a robustly tuned one)."""
        entry = CampaignController(label=label, scenario=scenario)
        return CampaignSpec.model_validate({**dict(self), "controllers": [*self.controllers, entry]})


def _entries(raw: Any, errors: list[dict]) -> list[ControllerEntry]:
    if raw is None:
        raw = default_entries()
    if not isinstance(raw, list) or not raw:
        errors.append({"field": "controllers", "value": raw, "message": "expected a non-empty list of "
                       "{controller, label?, gains?, tuning?}"})
        return []
    if len(raw) > MAX_CONTROLLERS:
        errors.append({"field": "controllers", "value": f"{len(raw)} entries",
                       "message": f"allowed: at most {MAX_CONTROLLERS} controllers"})
        return []
    entries = []
    for i, item in enumerate(raw):
        try:
            entries.append(ControllerEntry.model_validate(item))
        except ValidationError as exc:
            errors.extend(describe_errors(exc, prefix=f"controllers.{i}"))
    return entries


def _base_scenario(raw: Any, raw_controllers: Any, base_dir: Path | None) -> dict:
    """The base scenario as a validated dict (its controller: its own, else the first entry's)."""
    if raw is None:
        raise SpecValidationError([{"field": "base", "message": "required: the base scenario, a table or a path"}])
    if isinstance(raw, str):
        if base_dir is None and not is_preset(raw):
            raise SpecValidationError([{"field": "base", "value": raw,
                                        "message": "scenario paths are not accepted here; give the scenario inline"}])
        try:
            raw = load_document(raw if is_preset(raw) else Path(base_dir) / raw)
        except WmrlabError as exc:
            raise SpecValidationError([{"field": "base", "value": raw, "message": str(exc)}]) from None
    if not isinstance(raw, dict):
        raise SpecValidationError([{"field": "base", "value": raw, "message": "expected a table or a path"}])
    data = dict(raw)
    if "controller" not in data:
        first = raw_controllers[0] if isinstance(raw_controllers, list) and raw_controllers else {}
        default = controller_registry.names()[0]
        data["controller"] = first.get("controller", default) if isinstance(first, dict) else default
    return ScenarioSpec.parse(data, prefix="base").normalised()
