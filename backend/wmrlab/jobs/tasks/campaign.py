"""The `campaign` task: every controller on every sample, progress as the chunks complete, the samples and the
summary stored together at the end; with `tune`, a robust tuning first, stored as the job's tuning.

The campaign row exists from submission on (`CampaignStore.create`); an attempt resets it and starts over, so a
retried job stores its samples once. The worst samples' full runs are written one at a time as they are
simulated (a retry finds the ones stored already in their slots). Cancellation is polled between chunks (and between GA generations); a
cancelled campaign keeps its row, marked cancelled, with no samples.

A campaign whose client holds more than its share of the workers yields (`Turns`) and the job is queued again,
its progress saved as the job's checkpoint (`campaign_checkpoint`). In the robust tuning, between generations
or chunks of one: the seed it drew and the tuning's evaluated batches; the next attempt replays them into the
same stored tuning, its generations stored once. In the samples, between chunks: the samples done (with the
tuned spec, so a robust tuning is not run again); the next attempt goes on after them with the same draws.
"""

from __future__ import annotations

import time
from typing import Any

from wmrlab.db.job_states import JobStatus
from wmrlab.db.repositories.campaigns import CampaignStore
from wmrlab.jobs.context import TaskContext
from wmrlab.jobs.tasks.stored_runs import StoredRuns
from wmrlab.jobs.tasks.tuning_recorder import TuningRecorder
from wmrlab.jobs.tasks.turns import Turns

PROGRESS_SECONDS = 0.5  # at most one progress write per this interval (and the last one)


def campaign_task(payload: dict[str, Any], ctx: TaskContext) -> str:
    from wmrlab.campaigns import CampaignSpec, run_campaign
    from wmrlab.campaigns.expansion import layout
    from wmrlab.campaigns.runner import CampaignProgress
    from wmrlab.jobs.tasks.campaign_checkpoint import campaign_checkpoint, in_tuning, resumed_progress

    spec = CampaignSpec.parse(payload["spec"])
    store = CampaignStore(ctx.db)
    campaign_id = ctx.write(lambda s: store.create(
        s, job_id=ctx.job_id, name=payload.get("name") or spec.name, spec=spec.normalised(),
        content_hash=spec.content_hash(), seed=spec.seed, total=spec.evaluations))
    checkpoint = ctx.jobs.checkpoint(ctx.job_id)
    tuning_phase, tuning_id, resume = 0.0, None, None
    if checkpoint is not None and not in_tuning(checkpoint):  # a yielded attempt's samples (its tuning done)
        spec, tuning_id = CampaignSpec.parse(checkpoint["spec"]), checkpoint["tuning_id"]
        resume = resumed_progress(checkpoint)
        tuning_phase = 0.5 if tuning_id is not None else 0.0
    ctx.write(lambda s: store.start(s, campaign_id, layout(spec), spec.evaluations))
    turns = Turns(ctx)
    if in_tuning(checkpoint) or (checkpoint is None and payload.get("tune") and spec.tuning is not None):
        tuning_phase = 0.5
        tuned = _tune(spec, ctx, store, campaign_id, turns, checkpoint)
        if isinstance(tuned, str):
            return tuned
        spec, tuning_id = tuned
    progress = _Progress(ctx, store, campaign_id, start=tuning_phase, slots=len(spec.controllers))
    result = run_campaign(spec, on_progress=progress, should_stop=turns, resume=resume)
    if not result.complete and turns.yielded:
        return turns.hand_back(campaign_checkpoint(spec.normalised(), tuning_id, CampaignProgress.of(result)))
    extra = {"campaign_id": campaign_id}
    if not result.complete:  # a cancel request, or the lease was lost (then this write fails)
        ctx.complete([], {}, extra=extra, status=JobStatus.CANCELLED, before=lambda s: store.finish(
            s, campaign_id, status=JobStatus.CANCELLED, done=result.evaluations, elapsed=result.elapsed))
        return "cancelled"
    summary = result.summary()
    runs = _worst_runs(result, payload, ctx, campaign_id)

    def store_all(session) -> None:
        store.finish(session, campaign_id, status=JobStatus.SUCCEEDED, done=result.evaluations,
                     elapsed=result.elapsed, summary=summary, samples=result.arrays.sample_records(),
                     metrics=result.arrays.metric_records())

    runs.complete(extra=extra, before=store_all)
    return "succeeded"


class _Progress:
    """`on_progress` of the run: the job's progress and a `progress` event, the campaign's done count. The event
    counts simulations (`done` of `total`) and samples (`samples` of `total_samples`: `slots` controllers each)."""

    def __init__(self, ctx: TaskContext, store: CampaignStore, campaign_id: int, start: float = 0.0,
                 slots: int = 1):
        self.ctx, self.store, self.campaign_id = ctx, store, campaign_id
        self.start = start
        self.slots = max(1, slots)
        self._last = 0.0

    def __call__(self, done: int, total: int, elapsed: float) -> None:
        now = time.monotonic()
        if done < total and now - self._last < PROGRESS_SECONDS:
            return
        self._last = now
        rate = done / elapsed if elapsed > 0 else None
        data = {"campaign_id": self.campaign_id, "done": done, "total": total, "elapsed": elapsed,
                "eta": (total - done) / rate if rate else None,
                "samples": done // self.slots, "total_samples": total // self.slots}

        def write(session) -> None:
            self.store.progress(session, self.campaign_id, done)
            job = self.ctx.jobs.fenced(session, self.ctx.lease)
            job.progress = min(1.0, self.start + (1.0 - self.start) * done / total) if total else 1.0
            self.ctx.jobs.add_event(session, job, "progress", data)

        self.ctx.write(write)


def _tune(spec, ctx: TaskContext, store: CampaignStore, campaign_id: int, turns: Turns,
          checkpoint: dict[str, Any] | None):
    """The robust tuning, each generation stored and sent as a `generation` event, going on from `checkpoint`
    when the job saved one in it; (the campaign with the tuned controller added, the tuning's id), or the
    task's outcome when it is cancelled or yields."""
    from wmrlab.campaigns.expansion import layout
    from wmrlab.campaigns.robust import run_robust_tuning, with_tuned
    from wmrlab.jobs.tasks.campaign_checkpoint import tuning_checkpoint

    robust = spec.tuning
    total = robust.spec.total_generations + 1
    checkpoint = checkpoint or {}
    recorder = TuningRecorder(ctx, controller=robust.spec.controller, spec=robust.normalised(),
                              seed=robust.spec.seed, event={"campaign_id": campaign_id},
                              progress=lambda report: 0.5 * min(1.0, (report.generation + 1) / total),
                              kept=checkpoint.get("generations", 0))
    tuned = run_robust_tuning(spec, on_generation=recorder, should_stop=turns, resume=checkpoint.get("tuning"),
                              seed=checkpoint.get("seed"))
    result = tuned.result
    if result.stopped_by == "cancelled" and turns.yielded:
        return turns.hand_back(tuning_checkpoint(tuned.seed, recorder.tuning_id, len(result.history),
                                                 result.checkpoint))
    summary = {k: v for k, v in tuned.as_dict().items() if k != "history"}

    if result.stopped_by == "cancelled":
        def cancel(session) -> None:
            recorder.finish(session, result, summary)
            store.finish(session, campaign_id, status=JobStatus.CANCELLED, done=0, elapsed=result.elapsed)

        ctx.complete([], {}, extra={"campaign_id": campaign_id, "tuning_id": recorder.tuning_id},
                     status=JobStatus.CANCELLED, before=cancel)
        return "cancelled"
    extended = with_tuned(spec, tuned)
    ctx.write(lambda s: (recorder.finish(s, result, summary),
                         store.set_tuning(s, campaign_id, recorder.tuning_id, extended.normalised(),
                                          layout(extended), extended.evaluations)))
    return extended, recorder.tuning_id


def _worst_runs(result, payload: dict[str, Any], ctx: TaskContext, campaign_id: int) -> StoredRuns:
    """The spec's `worst_runs` worst samples of each controller, simulated with their full series as runs, each
    stored as soon as it is simulated: one series in memory at a time (each within the series budget, checked
    at submission)."""
    from wmrlab.scenario import ScenarioSpec

    runs = StoredRuns(ctx, write_each=True)
    count = result.spec.worst_runs
    if not count:
        return runs
    slot = 0
    for controller_slot, entry in enumerate(result.summary()["controllers"]):
        for worst in entry["worst"][:count]:
            spec = ScenarioSpec.parse(result.scenario(worst["sample"], controller_slot))
            runs.add(slot, spec, labels={"name": spec.name, "tags": payload.get("tags")}, seed=result.seed,
                     tags=["campaign", f"campaign-{campaign_id}", "worst"])
            slot += 1
    return runs
