"""The `simulate` task: one scenario with one or more controllers, one run each, stored together."""

from __future__ import annotations

from typing import Any

from wmrlab.core import simulate
from wmrlab.jobs.context import TaskContext
from wmrlab.jobs.tasks.runs import new_run
from wmrlab.spec import ScenarioSpec


def simulate_task(payload: dict[str, Any], ctx: TaskContext) -> str:
    entries = payload["runs"]
    computed, reused = [], {}
    for slot, entry in enumerate(entries):
        if ctx.should_stop():
            return "cancelled" if ctx.cancelled() else "fenced"
        spec = ScenarioSpec.parse(entry["scenario"])
        if not payload.get("force"):
            existing = ctx.runs.find_by_hash(spec.content_hash())
            if existing is not None:
                reused[slot] = existing
                continue
        result = simulate(spec.to_setup())
        computed.append(new_run(slot, spec, result, job_id=ctx.job_id, attempt=ctx.lease.attempt,
                                labels=payload))
        if len(entries) > 1:
            ctx.report((slot + 1) / len(entries), "progress",
                       {"done": slot + 1, "of": len(entries), "controller": spec.controller})
    ctx.complete(computed, reused)
    return "succeeded"
