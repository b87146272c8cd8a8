"""The `tune` task: a tuning (the GA or the spec's optimizer) whose every generation is stored as it completes; the best gains are then
simulated on each of the spec's scenarios and stored as runs of the tuning.

A tuning whose client holds more than its share of the workers yields (`Turns`): its evaluated batches are
saved as the job's checkpoint, with how many generations it stored, and the job is queued again; the next
attempt replays them without simulating into the same stored tuning (the generations stored are neither stored
nor sent again) and goes on with the same gains and history."""

from __future__ import annotations

from typing import Any

from wmrlab.db.job_states import JobStatus
from wmrlab.db.repositories.runs import finite_or_none
from wmrlab.jobs.context import TaskContext
from wmrlab.jobs.tasks.stored_runs import StoredRuns
from wmrlab.jobs.tasks.tuning_recorder import TuningRecorder
from wmrlab.jobs.tasks.turns import Turns


def tune_task(payload: dict[str, Any], ctx: TaskContext) -> str:
    from wmrlab.tuning import TuningSpec, run_tuning
    from wmrlab.tuning.leaders import Leaders
    from wmrlab.tuning.objective import PopulationObjective
    from wmrlab.tuning.optimizer_spec import MULTI_OBJECTIVE

    spec = TuningSpec.parse(payload["spec"], max_work=None)  # admitted at submission, within that budget
    objective = None  # the spec's own, evaluated here
    if ctx.fan_out is not None:
        objective = ctx.fan_out.wrap(PopulationObjective.for_spec(spec))
    leaders = None  # the best distinct gain sets, for a validation in another engine (a front has its own)
    if spec.optimizer.type not in MULTI_OBJECTIVE:
        objective = leaders = Leaders(objective or PopulationObjective.for_spec(spec), spec.controller,
                                      spec.objective)
    total = spec.total_generations + 1
    budget = spec.simulation_budget  # progress in simulations when the run has a budget, else in generations

    def progress(report) -> float:
        return min(1.0, (report.generation + 1) / total if budget is None else report.evaluations / budget)

    resume, kept = _resumed(ctx.jobs.checkpoint(ctx.job_id))
    recorder = TuningRecorder(ctx, controller=spec.controller, spec=spec.normalised(), seed=spec.seed,
                              progress=progress, kept=kept)
    turns = Turns(ctx)
    result = run_tuning(spec, on_generation=recorder, should_stop=turns, objective=objective,
                        resume=resume, chunked=ctx.fan_out is None)
    if result.stopped_by == "cancelled" and turns.yielded:
        return turns.hand_back({"tuning": result.checkpoint, "generations": len(result.history)})
    summary = {k: v for k, v in result.as_dict().items() if k not in ("history", "spec")}
    summary["best_objective"] = finite_or_none(summary["best_objective"])  # inf: cancelled before any batch
    if leaders is not None:
        summary["leaders"] = leaders.entries()
    extra = {"tuning_id": recorder.tuning_id}

    def finish_tuning(session) -> None:
        recorder.finish(session, result, summary)

    if result.stopped_by == "cancelled":  # a cancel request, or the lease was lost (then this write fails)
        ctx.complete([], {}, extra=extra, status=JobStatus.CANCELLED, before=finish_tuning)
        return "cancelled"
    if spec.validate_in is not None:  # [validate]: the best distinct gain sets again in that engine
        from wmrlab.tuning.validation import validate_tuning

        summary["validation"] = validate_tuning(spec, [r.as_dict() for r in result.history],
                                                (result.front or []) + summary.get("leaders", []))
    runs = StoredRuns(ctx)
    for slot, (scenario, _weight) in enumerate(spec.scenarios):
        runs.add(slot, scenario.with_controller(spec.controller, result.best_gains), labels=payload,
                 tuning_id=recorder.tuning_id, seed=result.seed, tags=["tuned"])
    runs.complete(extra=extra, before=finish_tuning)
    return "succeeded"


def _resumed(checkpoint: dict[str, Any] | None) -> tuple[dict[str, Any] | None, int]:
    """The tuning run's checkpoint a yielded attempt saved, and how many generations it stored (kept, neither
    stored nor sent again); a checkpoint of the run alone (an older attempt's) keeps none."""
    if checkpoint is None or "tuning" not in checkpoint:
        return checkpoint, 0
    return checkpoint["tuning"], int(checkpoint["generations"])
