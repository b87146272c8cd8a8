"""The stepping runtime of what wmrlab stores or ships: a scenario with gains over its own, a stored run (its
scenario and gains), a stored tuning (its first scenario with the best gains), each labelled with where it came
from (the provenance an export writes beside the constants)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING

from wmrlab.errors import SpecError

if TYPE_CHECKING:
    from wmrlab.core.runtime import SteppingController
    from wmrlab.scenario import ScenarioSpec


def runtime_of(spec: ScenarioSpec, gains: Mapping[str, float] | None, output: str, provenance: str
               ) -> SteppingController:
    """The stepping runtime of `spec` with `gains` over its own, labelled with `provenance`."""
    from wmrlab.core.runtime import SteppingController

    if gains:
        unknown = sorted(set(gains) - set(spec.full_gains()))
        if unknown:
            raise SpecError(f"gains.{unknown[0]}", gains[unknown[0]],
                            f"unknown gain for {spec.controller}; allowed: {', '.join(spec.full_gains())}")
        spec = spec.with_controller(spec.controller, {**spec.full_gains(), **dict(gains)})
    runtime = SteppingController(spec.to_setup(), output=output)
    runtime.provenance = provenance
    return runtime


def stored_runtime(db, *, run: int | None = None, tuning: int | None = None,
                   gains: Mapping[str, float] | None = None, output: str = "torque") -> SteppingController:
    """The runtime of stored run `run` (its scenario and gains) or of tuning `tuning` (its first scenario with
    the best gains found); exactly one of them."""
    from wmrlab.scenario import ScenarioSpec

    if (run is None) == (tuning is None):
        raise SpecError("source", {"run": run, "tuning": tuning}, "give exactly one of run or tuning")
    if run is not None:
        from wmrlab.db.repositories import RunStore

        record = RunStore(db).get(run)
        spec = ScenarioSpec.parse(record.scenario)
        return runtime_of(spec.with_controller(record.controller, dict(record.gains)), gains, output,
                          f"run {record.id} (scenario {record.scenario_hash[:12]})")
    from wmrlab.db.repositories import TuningStore
    from wmrlab.tuning import TuningSpec

    record = TuningStore(db).get(tuning)
    if not record.best_gains:
        raise SpecError("tuning", tuning, "this tuning has no best gains yet (not finished)")
    spec = TuningSpec.parse(record.spec, max_work=None).scenarios[0][0]
    return runtime_of(spec.with_controller(record.controller, dict(record.best_gains)), gains, output,
                      f"tuning {record.id} (best objective {record.best_objective:.6g})")


def scenario_runtime(source: str, gains: Mapping[str, float] | None = None,
                     output: str = "torque") -> SteppingController:
    """The runtime of a scenario file or shipped preset named by `source` (`thesis/linear-origin-bsc`)."""
    from pathlib import Path

    from wmrlab.scenario.loading import load_scenario
    from wmrlab.scenario.presets import is_preset, preset_path

    path = Path(source)
    if is_preset(source) or (not path.exists() and not path.suffix):
        path = preset_path(source)
    return runtime_of(load_scenario(path), gains, output, f"scenario {source}")
