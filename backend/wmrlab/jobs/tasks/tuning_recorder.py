"""A GA tuning stored as it runs, under the job's lease: the tuning row, every generation (stored, and sent as
a `generation` event with the job's progress), and the final state. Serves the `tune` task and the robust
tuning that a `campaign` task runs first."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from sqlalchemy.orm import Session

from wmrlab.jobs.context import TaskContext
from wmrlab.tuning.result import GenerationReport, TuningResult


class TuningRecorder:
    """`on_generation` of `run_tuning`. `progress(report)` is the job's progress after that generation;
    `event` is added to every `generation` event's data (e.g. the campaign's id). `kept`: the generations the
    job's yielded attempt stored; a resumed run replays them, and they are neither stored nor sent again."""

    def __init__(self, ctx: TaskContext, *, controller: str, spec: dict[str, Any], seed: int | None,
                 progress: Callable[[GenerationReport], float], event: dict[str, Any] | None = None,
                 kept: int = 0):
        self.ctx = ctx
        self.progress = progress
        self.event = event or {}
        self.kept = kept
        self.tuning_id: int = ctx.write(lambda s: ctx.tunings.start(s, ctx.job_id, controller, spec, seed,
                                                                    keep=kept))

    def __call__(self, report: GenerationReport) -> None:
        if report.generation < self.kept:
            return
        def write(session: Session) -> None:
            self.ctx.tunings.add_generation(session, self.tuning_id, report)
            job = self.ctx.jobs.fenced(session, self.ctx.lease)
            job.progress = self.progress(report)
            self.ctx.jobs.add_event(session, job, "generation",
                                    {"tuning_id": self.tuning_id, **self.event, **report.as_dict()})

        self.ctx.write(write)

    def finish(self, session: Session, result: TuningResult, summary: dict[str, Any]) -> None:
        """The tuning's final state in the caller's transaction; `summary` is stored as its result."""
        self.ctx.tunings.finish(session, self.tuning_id, best_gains=result.best_gains,
                                best_objective=result.best_objective, stopped_by=result.stopped_by,
                                result=summary, seed=result.seed)
