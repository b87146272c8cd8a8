"""The `simulate` task: one scenario with one or more controllers, one run each, stored together."""

from __future__ import annotations

from typing import Any

from wmrlab.core.specialise import compile_in_turn
from wmrlab.jobs.context import TaskContext
from wmrlab.jobs.tasks.stored_runs import StoredRuns
from wmrlab.scenario import ScenarioSpec


def simulate_task(payload: dict[str, Any], ctx: TaskContext) -> str:
    entries = payload["runs"]
    specs = [ScenarioSpec.parse(entry["scenario"]) for entry in entries]
    if len(specs) > 1:  # on a machine's first run, jobs side by side share the compiling of their loops
        compile_in_turn([spec.to_setup() for spec in specs
                         if payload.get("force") or ctx.runs.find_by_hash(spec.content_hash()) is None],
                        start=ctx.job_id)
    runs = StoredRuns(ctx)
    for slot, spec in enumerate(specs):
        if ctx.should_stop():
            return "cancelled" if ctx.cancelled() else "fenced"
        simulated = runs.add(slot, spec, reuse=not payload.get("force"), labels=payload,
                             tuning_id=payload.get("tuning_id"))
        if simulated and len(entries) > 1:
            ctx.report((slot + 1) / len(entries), "progress",
                       {"done": slot + 1, "of": len(entries), "controller": spec.controller})
    runs.complete()
    return "succeeded"
