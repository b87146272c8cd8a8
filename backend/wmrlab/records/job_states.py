"""The life of a job: its status and its kind, the one vocabulary of the jobs table, the job records, the
dispatcher, the tasks and the API (whose Literals are made from these). A campaign's row takes the same
statuses as its job (see `CampaignStore`)."""

from __future__ import annotations

from enum import StrEnum


class JobStatus(StrEnum):
    QUEUED = "queued"  # waiting for a dispatcher to claim it
    RUNNING = "running"  # claimed: a lease owner is executing it and renews the lease
    SUCCEEDED = "succeeded"  # its results are stored (run_ids, tuning_id, campaign_id in the job's result)
    FAILED = "failed"  # the task raised, or its lease expired max_attempts times; `error` says why
    CANCELLED = "cancelled"  # cancelled while queued, or stopped cooperatively while running

    @property
    def finished(self) -> bool:
        return self in FINISHED


FINISHED = frozenset({JobStatus.SUCCEEDED, JobStatus.FAILED, JobStatus.CANCELLED})


class JobKind(StrEnum):
    """The registered task a job runs (`wmrlab.jobs.tasks.TASKS`)."""

    SIMULATE = "simulate"  # one scenario with one or more controllers, a run each (POST /api/jobs)
    TUNE = "tune"  # a GA tuning, its history and the tuned gains' runs (POST /api/jobs)
    CAMPAIGN = "campaign"  # a robustness campaign, optionally after a robust tuning (POST /api/campaigns)
    # a fair benchmark: every cell a tuning, stored as it finishes (POST /api/benchmarks)
    BENCHMARK = "benchmark"
    VALIDATE = "validate"  # a tuning's best gain sets again in MuJoCo (POST /api/tunings/{id}/validate)


JOB_STATUSES: tuple[str, ...] = tuple(s.value for s in JobStatus)
JOB_KINDS: tuple[str, ...] = tuple(k.value for k in JobKind)
