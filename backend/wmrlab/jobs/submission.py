"""Turning a request (a scenario with its controllers, or a tuning spec) into a validated job payload.

Payloads hold normalised documents only, so that a worker re-validates exactly what was accepted.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from typing import Any

from wmrlab.db.job_states import JobKind
from wmrlab.db.records import JobRecord
from wmrlab.db.repositories import JobStore, RunStore
from wmrlab.jobs.run_names import run_name
from wmrlab.scenario import ScenarioSpec, SpecValidationError


@dataclass(frozen=True)
class Labels:
    """What the user calls the runs a job stores."""

    name: str | None = None
    tags: list[str] = field(default_factory=list)
    notes: str | None = None

    def as_dict(self) -> dict[str, Any]:
        return {"name": self.name, "tags": list(self.tags), "notes": self.notes}


def request_hash(body: Any) -> str:
    return hashlib.sha256(json.dumps(body, sort_keys=True, separators=(",", ":")).encode()).hexdigest()


def simulation_specs(scenario: Any, controllers: list[str] | None = None,
                     gains: dict[str, dict[str, float]] | None = None) -> list[ScenarioSpec]:
    """One ScenarioSpec per controller, each named for its controller (`run_name`); errors name `scenario.…`
    or `gains.<controller>.…`."""
    if not isinstance(scenario, dict):
        raise SpecValidationError([{"field": "scenario", "value": scenario, "message": "expected an object"}])
    gains = gains or {}
    if controllers is None:
        if gains:
            own = scenario.get("controller")
            unknown = [c for c in gains if c != own]
            if unknown:
                raise SpecValidationError([{"field": f"gains.{unknown[0]}", "value": gains[unknown[0]],
                                            "message": "gains for a controller that is not simulated; "
                                                       "list it in `controllers`"}])
            scenario = {**scenario, "gains": gains[own]}
        return [ScenarioSpec.parse(scenario, prefix="scenario")]
    errors: list[dict] = []
    for name in gains:
        if name not in controllers:
            errors.append({"field": f"gains.{name}", "value": gains[name],
                           "message": f"not among the controllers simulated: {', '.join(controllers)}"})
    own = scenario.get("controller")
    if own is None and len(controllers) == 1:
        own = controllers[0]  # the scenario's gains are the only controller's
    if "gains" in scenario and not all(name in gains for name in controllers) and own not in controllers:
        errors.append({"field": "scenario.gains", "value": scenario["gains"], "message": (
            "the scenario names no controller, so its gains belong to none of the controllers simulated; name "
            "`scenario.controller` or give each controller's gains in `gains`" if own is None else
            f"gains of scenario.controller {own!r}, which is not among the controllers simulated: "
            f"{', '.join(controllers)}")})
    specs = []
    for name in controllers:
        data = {**scenario, "controller": name}
        if isinstance(scenario.get("name"), str):
            data["name"] = run_name(scenario["name"], scenario.get("controller"), name, len(controllers))
        if name in gains:
            data["gains"] = gains[name]
        elif own != name:
            data.pop("gains", None)  # a scenario's own gains belong to its own controller
        try:
            specs.append(ScenarioSpec.parse(data, prefix="scenario"))
        except SpecValidationError as exc:
            for error in exc.errors:
                if name in gains and error["field"].startswith("scenario.gains"):
                    error = {**error, "field": error["field"].replace("scenario.gains", f"gains.{name}", 1)}
                if error not in errors:
                    errors.append(error)
    if errors:
        raise SpecValidationError(errors)
    return specs


def check_series_budget(specs, budget: int, field: str = "scenario.duration",
                        remedy: str = "shorten the run or raise dt") -> None:
    """Refuse a scenario whose stored time series would exceed `budget` samples (steps + 1), with the figure."""
    for spec in specs:
        samples = round(spec.duration / spec.dt) + 1
        if samples > budget:
            raise SpecValidationError([{
                "field": field, "value": spec.duration,
                "message": f"duration/dt + 1 = {samples:,} samples of time series exceeds this service's budget "
                           f"of {budget:,} per run (WMRLAB_MAX_SERIES_SAMPLES); {remedy}"}])


def simulate_payload(specs: list[ScenarioSpec], labels: Labels, force: bool = False,
                     tuning_id: int | None = None) -> dict[str, Any]:
    """`tuning_id`: the stored tuning whose gains these are; its runs are labelled with it."""
    payload = {
        "runs": [{"scenario": s.normalised(), "content_hash": s.content_hash()} for s in specs],
        "force": force,
        **labels.as_dict(),
    }
    if tuning_id is not None:
        payload["tuning_id"] = tuning_id
    return payload


def tuned_simulation(tunings, tuning_id: int, controllers: list[str] | None, gains: dict | None):
    """The controller and gains of a stored tuning for a simulate request that names it; errors name `tuning`
    (not stored, no gains yet) or `controllers`/`gains` (the tuning chooses them)."""
    from wmrlab.db.errors import NotFoundError

    try:
        record = tunings.get(tuning_id)
    except NotFoundError:
        raise SpecValidationError([{"field": "tuning", "value": tuning_id,
                                    "message": "no tuning with this id is stored"}]) from None
    if not record.best_gains:
        raise SpecValidationError([{"field": "tuning", "value": tuning_id,
                                    "message": "this tuning has no best gains yet (running or failed)"}])
    for name, value in (("controllers", controllers), ("gains", gains)):
        if value is not None and (name == "gains" or value != [record.controller]):
            raise SpecValidationError([{"field": name, "value": value, "message": (
                f"the tuning {tuning_id} gives the controller ({record.controller}) and its gains: "
                f"leave {name} out")}])
    return [record.controller], {record.controller: dict(record.best_gains)}


def tuning_spec(data: Any, max_work: float):
    """A TuningSpec from a request body's `spec` within the service's work budget; errors name `spec.…`."""
    from wmrlab.tuning import TuningSpec

    try:
        return TuningSpec.parse(data, max_work=max_work)
    except SpecValidationError as exc:
        raise SpecValidationError([{**e, "field": f"spec.{e['field']}"} for e in exc.errors]) from None


def tune_payload(spec, labels: Labels) -> dict[str, Any]:
    return {"spec": spec.normalised(), "content_hash": spec.content_hash(), **labels.as_dict()}


def submit(jobs: JobStore, runs: RunStore, kind: JobKind, payload: dict[str, Any], *, max_attempts: int,
           idempotency_key: str | None = None, body_hash: str | None = None,
           client: str | None = None) -> tuple[JobRecord, bool]:
    """Queue a job. A simulation whose every run is stored already (same hash, no `force`) is answered at once:
    the job is created succeeded with those runs, nothing is recomputed."""
    finished = None
    if kind is JobKind.SIMULATE and not payload.get("force"):
        existing = [runs.find_by_hash(r["content_hash"]) for r in payload["runs"]]
        if all(run_id is not None for run_id in existing):
            finished = {"run_ids": existing, "reused_run_ids": existing}
            runs.label_with_tuning(existing, payload.get("tuning_id"))  # the tuning's gains: its runs
    return jobs.submit(kind, payload, max_attempts=max_attempts, idempotency_key=idempotency_key,
                       request_hash=body_hash, finished_result=finished, client=client)
