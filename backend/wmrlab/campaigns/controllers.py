"""The controllers a campaign compares: each with its default gains, its own gains, or a tuning's result.

    [[controllers]]
    controller = "bsc_npid"                 # its default gains (the thesis's, Table 5.1)
    [[controllers]]
    controller = "bsc_npid"
    label = "BSC+NPID, robust"
    tuning = "../results/robust.json"       # best_gains of `wmrlab tune --out FILE` (or --json)
    [[controllers]]
    controller = "bsc_pid"
    gains = { kp1 = 60.0 }                  # the default gains with these replaced

A stored tuning is named by its id (`tuning = 12`) where a service resolves it.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

from pydantic import BaseModel, ConfigDict, Field

from wmrlab.core import controllers
from wmrlab.errors import SpecError, WmrlabError
from wmrlab.scenario.errors import SpecValidationError
from wmrlab.scenario.presets import is_preset, preset_path
from wmrlab.scenario.controller_name import ControllerName
from wmrlab.scenario.schema import ScenarioSpec

# A stored tuning's (controller, best gains) by id; the service passes one, files need none.
TuningResolver = Callable[[int], tuple[str, dict[str, float]]]
MAX_CONTROLLERS = 12


class ControllerEntry(BaseModel):
    """One entry of `[[controllers]]` as written."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True, strict=True)

    controller: ControllerName
    label: str | None = Field(None, min_length=1, max_length=60)
    gains: dict[str, float] = Field(default_factory=dict)
    tuning: str | int | None = Field(None, description="A tuning result file, a shipped one as `preset:NAME`, or a "
                                                       "stored tuning's id")


class CampaignController(BaseModel):
    """A resolved entry: its label and the base scenario with its controller and complete gains."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    label: str
    scenario: ScenarioSpec

    @property
    def controller(self) -> str:
        return self.scenario.controller

    @property
    def gains(self) -> dict[str, float]:
        return self.scenario.full_gains()

    def normalised(self) -> dict[str, Any]:
        return {"controller": self.controller, "label": self.label, "gains": self.gains}


def default_entries() -> list[dict]:
    """The thesis's three controllers with the thesis's gains (baselines and plug-ins are named explicitly)."""
    return [{"controller": c.name} for c in controllers.thesis()]


def resolve(index: int, entry: ControllerEntry, base: dict, base_dir: Path | None,
            tunings: TuningResolver | None) -> CampaignController:
    """The entry's scenario: `base` with the entry's controller and gains (tuning result, then `gains`)."""
    field = f"controllers.{index}"
    gains: dict[str, float] = {}
    if base.get("controller") == entry.controller:
        gains.update(base.get("gains") or {})
    if entry.tuning is not None:
        gains.update(_tuned_gains(f"{field}.tuning", entry.tuning, entry.controller, base_dir, tunings))
    gains.update(entry.gains)
    data = {**base, "controller": entry.controller, "gains": gains}
    try:
        scenario = ScenarioSpec.parse(data)
    except SpecValidationError as exc:
        errors = []
        for error in exc.errors:
            name = error["field"]
            errors.append({**error, "field": f"{field}.{name}" if name.startswith("gains") else f"base.{name}"})
        raise SpecValidationError(errors) from None
    return CampaignController(label=entry.label or _default_label(entry), scenario=scenario)


def _default_label(entry: ControllerEntry) -> str:
    label = controllers.get(entry.controller).label
    if isinstance(entry.tuning, int):
        return f"{label} (tuning {entry.tuning})"
    if isinstance(entry.tuning, str):
        return f"{label} ({Path(entry.tuning).stem})"
    return f"{label} (own gains)" if entry.gains else label


def _tuned_gains(field: str, ref: str | int, controller: str, base_dir: Path | None,
                 tunings: TuningResolver | None) -> dict[str, float]:
    if isinstance(ref, int):
        if tunings is None:
            raise SpecValidationError([{"field": field, "value": ref, "message": "a stored tuning is resolved by "
                                        "the service; here give a tuning result file (wmrlab tune --out FILE)"}])
        try:
            tuned_controller, gains = tunings(ref)
        except WmrlabError as exc:
            raise SpecValidationError([{"field": field, "value": ref, "message": str(exc)}]) from None
    elif is_preset(ref):
        tuned_controller, gains = _result_file(field, _shipped_result(field, ref))
    else:
        if base_dir is None:
            raise SpecValidationError([{"field": field, "value": ref,
                                        "message": "tuning files are not accepted here; give the gains inline"}])
        tuned_controller, gains = _result_file(field, Path(base_dir) / ref)
    if tuned_controller not in (None, controller):
        raise SpecValidationError([{"field": field, "value": ref,
                                    "message": f"tunes {tuned_controller}, not {controller}"}])
    if not gains:
        raise SpecValidationError([{"field": field, "value": ref, "message": "has no best gains (unfinished?)"}])
    return {name: float(value) for name, value in gains.items()}


def _shipped_result(field: str, ref: str) -> Path:
    try:
        return preset_path(ref)
    except SpecError as exc:
        raise SpecValidationError([{"field": field, "value": ref, "message": exc.allowed}]) from None


def _result_file(field: str, path: Path) -> tuple[str | None, dict[str, float]]:
    if not path.is_file():
        raise SpecValidationError([{"field": field, "value": str(path), "message": "no such file"}])
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise SpecValidationError([{"field": field, "value": str(path),
                                    "message": f"not a tuning result (JSON): {exc}"}]) from None
    gains = data.get("best_gains") if isinstance(data, dict) else None
    if not isinstance(gains, dict) or not all(isinstance(v, (int, float)) and not isinstance(v, bool)
                                              for v in gains.values()):
        raise SpecValidationError([{"field": field, "value": str(path),
                                    "message": "expected a tuning result with `best_gains` (wmrlab tune --out FILE)"}])
    return data.get("controller"), gains
