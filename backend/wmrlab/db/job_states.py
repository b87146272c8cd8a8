"""The job vocabulary (statuses, kinds) the jobs table stores: declared in `wmrlab.records.job_states`, below the
reports and the API that read it, and named here for the storage layer's modules."""

from __future__ import annotations

from wmrlab.records.job_states import FINISHED, JOB_KINDS, JOB_STATUSES, JobKind, JobStatus  # noqa: F401
