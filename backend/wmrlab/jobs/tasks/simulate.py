"""The `simulate` task: one scenario with one or more controllers, one run each, stored together."""

from __future__ import annotations

from typing import Any

from wmrlab.jobs.context import TaskContext
from wmrlab.jobs.tasks.stored_runs import StoredRuns
from wmrlab.scenario import ScenarioSpec


def simulate_task(payload: dict[str, Any], ctx: TaskContext) -> str:
    entries = payload["runs"]
    runs = StoredRuns(ctx)
    for slot, entry in enumerate(entries):
        if ctx.should_stop():
            return "cancelled" if ctx.cancelled() else "fenced"
        spec = ScenarioSpec.parse(entry["scenario"])
        simulated = runs.add(slot, spec, reuse=not payload.get("force"), labels=payload)
        if simulated and len(entries) > 1:
            ctx.report((slot + 1) / len(entries), "progress",
                       {"done": slot + 1, "of": len(entries), "controller": spec.controller})
    runs.complete()
    return "succeeded"
