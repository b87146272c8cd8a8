"""Turning a campaign request into a validated job payload and the campaign row that follows it.

The payload holds the normalised spec with its seed fixed (drawn here when the request gives none), so a
retried job draws the same samples, and every gain explicit (stored tunings resolved at submission).
"""

from __future__ import annotations

from typing import Any

from wmrlab.db.errors import NotFoundError
from wmrlab.db.job_states import JobKind
from wmrlab.db.records import JobRecord
from wmrlab.db.repositories import JobStore, RunStore, TuningStore
from wmrlab.db.repositories.campaigns import CampaignStore
from wmrlab.errors import WmrlabError
from wmrlab.jobs.submission import Labels, check_series_budget, submit
from wmrlab.scenario import SpecValidationError


def stored_tunings(tunings: TuningStore):
    """A resolver of `tuning = <id>` entries: the stored tuning's controller and best gains."""

    def resolve(tuning_id: int) -> tuple[str, dict[str, float]]:
        try:
            record = tunings.get(tuning_id)
        except NotFoundError:
            raise WmrlabError(f"no tuning {tuning_id} is stored") from None
        return record.controller, dict(record.best_gains or {})

    return resolve


def campaign_spec(data: Any, tunings: TuningStore, tune: bool = False):
    """A CampaignSpec from a request body's `spec`, its seed fixed; errors name `spec.…`."""
    from wmrlab.campaigns import CampaignSpec
    from wmrlab.campaigns.runner import fresh_seed

    try:
        spec = CampaignSpec.parse(data, tunings=stored_tunings(tunings))
    except SpecValidationError as exc:
        raise SpecValidationError([{**e, "field": f"spec.{e['field']}"} for e in exc.errors]) from None
    if tune and spec.tuning is None:
        raise SpecValidationError([{"field": "tune", "value": True,
                                    "message": "the spec has no `tuning` table to tune with"}])
    return spec if spec.seed is not None else spec.with_seed(fresh_seed())


def check_worst_runs_budget(spec, budget: int) -> None:
    """The worst samples a campaign stores as full runs keep the series budget of every stored run: a campaign
    whose runs would exceed it is refused with the figure (its samples alone store no series)."""
    if spec.worst_runs:
        check_series_budget([spec.base], budget, field="spec.base.duration",
                            remedy="shorten the run, raise dt, or set worst_runs = 0 (the samples' metrics "
                                   "need no stored series)")


def campaign_payload(spec, labels: Labels, tune: bool = False) -> dict[str, Any]:
    return {"spec": spec.normalised(), "content_hash": spec.content_hash(), "tune": tune, **labels.as_dict()}


def submit_campaign(jobs: JobStore, runs: RunStore, campaigns: CampaignStore, spec, payload: dict[str, Any], *,
                    max_attempts: int, idempotency_key: str | None = None,
                    body_hash: str | None = None, client: str | None = None) -> tuple[JobRecord, int, bool]:
    """Queue the job and create its campaign row; returns (job, campaign id, created)."""
    job, created = submit(jobs, runs, JobKind.CAMPAIGN, payload, max_attempts=max_attempts,
                          idempotency_key=idempotency_key, body_hash=body_hash, client=client)
    with campaigns.db.write() as session:
        campaign_id = campaigns.create(session, job_id=job.id, name=payload.get("name") or spec.name,
                                       spec=payload["spec"], content_hash=payload["content_hash"], seed=spec.seed,
                                       total=spec.evaluations)
    return job, campaign_id, created
