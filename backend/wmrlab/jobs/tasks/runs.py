"""From a simulated scenario to a run ready for storage (metrics, packed series, provenance)."""

from __future__ import annotations

import hashlib
import json
import math
from typing import Any

from wmrlab import MODEL_VERSION
from wmrlab.core import SimulationResult
from wmrlab.core.control_rate import step_for
from wmrlab.db import series as series_codec
from wmrlab.db.records import NewRun
from wmrlab.jobs.provenance import provenance
from wmrlab.scenario import ScenarioSpec

_PER_CONTROLLER = ("controller", "gains", "name")


def scenario_part(normalised: dict[str, Any]) -> dict[str, Any]:
    """The controller-independent part of a normalised scenario, shared by its runs with every controller."""
    return {k: v for k, v in normalised.items() if k not in _PER_CONTROLLER}


def scenario_part_hash(normalised: dict[str, Any]) -> str:
    blob = json.dumps({"scenario": scenario_part(normalised), "model": MODEL_VERSION}, sort_keys=True,
                      separators=(",", ":"))
    return hashlib.sha256(blob.encode()).hexdigest()


def new_run(slot: int, spec: ScenarioSpec, result: SimulationResult, *, job_id: int | None,
            attempt: int | None, labels: dict[str, Any], tuning_id: int | None = None,
            seed: int | None = None, tags: list[str] | None = None) -> NewRun:
    normalised = spec.normalised()
    content_hash = spec.content_hash()
    record = provenance(content_hash=content_hash, job_id=job_id, attempt=attempt, seed=seed, tuning_id=tuning_id)
    if spec.control.rate is not None:  # a sampled controller: the step it ran at, and whether wmrlab's choice
        chosen = math.isclose(spec.dt, step_for(spec.control.rate), rel_tol=1e-12)
        record["step"] = {"dt": spec.dt, "steps_per_sample": round(1.0 / (spec.control.rate * spec.dt)),
                          "chosen": chosen}
    return NewRun(
        slot=slot, controller=spec.controller, content_hash=content_hash,
        scenario_hash=scenario_part_hash(normalised), scenario_body=scenario_part(normalised),
        scenario=normalised, gains=normalised["gains"], metrics=result.metrics.as_dict(),
        series=series_codec.pack(result.series), series_shape=result.series.shape,
        series_channels=list(result.channel_names), series_encoding=series_codec.ENCODING,
        provenance=record,
        name=labels.get("name") or spec.name, notes=labels.get("notes"),
        tags=list(labels.get("tags") or []) + list(tags or []), tuning_id=tuning_id,
    )
