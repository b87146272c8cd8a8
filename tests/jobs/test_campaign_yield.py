"""A campaign that yields its worker between chunks saves its samples done as a checkpoint and is queued again; the
next attempt goes on after them (its robust tuning not run again) and stores what a campaign never stopped
stores, in the task run in this process on each backend."""

from __future__ import annotations

from wmrlab.campaigns import runner
from wmrlab.db.repositories import JobStore
from wmrlab.db.repositories.campaigns import CampaignStore
from wmrlab.jobs import context
from wmrlab.jobs.campaign_submission import campaign_payload, campaign_spec, submit_campaign
from wmrlab.jobs.submission import Labels
from wmrlab.jobs.tasks import turns
from wmrlab.jobs.tasks.campaign import campaign_task

# enough samples for several chunks: the first chunk is a short one, the next ones are polled before
CAMPAIGN = {"base": {"duration": 1.0}, "samples": 1500, "seed": 5, "controllers": [{"controller": "bsc"}],
            "vary": {"initial_pose": {"y": {"uniform": [-0.5, 0.5]}}},
            "tuning": {"controller": "bsc", "samples": 3, "population": 4, "generations": 2, "seed": 3}}


def _attempt(stores, job_id: int) -> str:
    (claimed,) = stores.jobs.claim("test", 1, 60)
    assert claimed.job.id == job_id
    return campaign_task(claimed.job.payload, context.TaskContext(stores.db, claimed.lease))


def _submitted(stores, name: str) -> tuple[int, int]:
    spec = campaign_spec({**CAMPAIGN, "name": name}, stores.tunings, True)
    job, campaign_id, _ = submit_campaign(stores.jobs, stores.runs, CampaignStore(stores.db), spec,
                                          campaign_payload(spec, Labels(), True), max_attempts=3)
    return job.id, campaign_id


def test_a_yielded_campaign_resumes_after_its_samples_to_the_result_of_one_never_stopped(stores, monkeypatch):
    campaigns = CampaignStore(stores.db)
    whole_job, whole_id = _submitted(stores, "never stopped")
    assert _attempt(stores, whole_job) == "succeeded"

    job, campaign_id = _submitted(stores, "yields once")
    monkeypatch.setattr(turns, "YIELD_CHECK_SECONDS", 0.0)
    monkeypatch.setattr(runner, "CHUNK_SECONDS", 0.005)  # chunks after the first of a few samples, on any machine
    calls = []

    def yield_at_the_second_poll(self, lease):
        calls.append(lease.job_id)
        return len(calls) == 2

    monkeypatch.setattr(JobStore, "should_yield", yield_at_the_second_poll)
    assert _attempt(stores, job) == "yielded"
    checkpoint = stores.jobs.checkpoint(job)
    assert 0 < checkpoint["samples"] < CAMPAIGN["samples"] and checkpoint["tuning_id"] is not None
    first = stores.jobs.get(job)
    assert (first.status, first.attempts) == ("queued", 0)
    assert _attempt(stores, job) == "succeeded"

    done, whole = campaigns.get(campaign_id), campaigns.get(whole_id)
    assert done.tuning_id == checkpoint["tuning_id"]  # the tuning of the first attempt, not a second one
    assert [g.generation for g in stores.tunings.get(done.tuning_id).history] == [0, 1, 2]
    assert done.done == done.total == whole.total
    assert done.spec["controllers"] == whole.spec["controllers"]
    assert done.summary == whole.summary
    assert campaigns.count_samples(campaign_id) == CAMPAIGN["samples"]
