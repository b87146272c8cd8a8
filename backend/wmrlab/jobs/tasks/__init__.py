"""The registry of tasks a job may name; a job's payload is JSON, never a pickled callable."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from wmrlab.db.job_states import JobKind
from wmrlab.jobs.context import TaskContext
from wmrlab.jobs.tasks.benchmark import benchmark_task
from wmrlab.jobs.tasks.campaign import campaign_task
from wmrlab.jobs.tasks.simulate import simulate_task
from wmrlab.jobs.tasks.tune import tune_task
from wmrlab.jobs.tasks.validate import validate_task


@dataclass(frozen=True)
class Task:
    name: str
    run: Callable[[dict[str, Any], TaskContext], str]
    # cooperative: the task polls for cancellation itself (between generations); otherwise the dispatcher
    # ends the job as cancelled at its next heartbeat and the task's late result is fenced out
    cooperative_cancel: bool


TASKS: dict[str, Task] = {
    JobKind.SIMULATE.value: Task(JobKind.SIMULATE.value, simulate_task, cooperative_cancel=False),
    JobKind.TUNE.value: Task(JobKind.TUNE.value, tune_task, cooperative_cancel=True),
    JobKind.CAMPAIGN.value: Task(JobKind.CAMPAIGN.value, campaign_task, cooperative_cancel=True),
    JobKind.BENCHMARK.value: Task(JobKind.BENCHMARK.value, benchmark_task, cooperative_cancel=True),
    JobKind.VALIDATE.value: Task(JobKind.VALIDATE.value, validate_task, cooperative_cancel=False),
}
