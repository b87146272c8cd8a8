"""A campaign that yields its worker saves its progress as a checkpoint and is queued again: yielded in its robust
tuning, the next attempt replays the tuning's evaluated generations into the same stored tuning (with the seed
the campaign drew); yielded in its samples, the next attempt goes on after them (its tuning not run again). The
campaign ends storing what a campaign never stopped stores, in the task run in this process on each backend."""

from __future__ import annotations

import itertools
from collections import Counter

from wmrlab.campaigns import CampaignSpec, robust, runner
from wmrlab.db.repositories import JobStore
from wmrlab.db.repositories.campaigns import CampaignStore
from wmrlab.jobs import context
from wmrlab.jobs.campaign_submission import campaign_payload, campaign_spec, submit_campaign
from wmrlab.jobs.submission import Labels
from wmrlab.jobs.tasks import turns
from wmrlab.jobs.tasks.campaign import campaign_task
from wmrlab.tuning import runner as tuning_runner

# enough samples for several chunks: the first chunk is a short one, the next ones are polled before
CAMPAIGN = {"base": {"duration": 1.0}, "samples": 1500, "seed": 5, "controllers": [{"controller": "bsc"}],
            "vary": {"initial_pose": {"y": {"uniform": [-0.5, 0.5]}}},
            "tuning": {"controller": "bsc", "samples": 3, "population": 4, "generations": 2, "seed": 3}}


def _attempt(stores, job_id: int) -> str:
    (claimed,) = stores.jobs.claim("test", 1, 60)
    assert claimed.job.id == job_id
    return campaign_task(claimed.job.payload, context.TaskContext(stores.db, claimed.lease))


def _submitted(stores, data: dict) -> tuple[int, int]:
    """The campaign's job; a spec without a seed goes into the payload as it is (the task draws one)."""
    spec = campaign_spec(data, stores.tunings, True) if "seed" in data else CampaignSpec.parse(data)
    job, campaign_id, _ = submit_campaign(stores.jobs, stores.runs, CampaignStore(stores.db), spec,
                                          campaign_payload(spec, Labels(), True), max_attempts=3)
    return job.id, campaign_id


def _queued_again(stores, job: int) -> None:
    record = stores.jobs.get(job)
    assert (record.status, record.attempts) == ("queued", 0)


def _scores(tuning) -> list[tuple]:
    return [(g.generation, g.best, g.mean, g.worst, g.best_gains, g.evaluations, g.diverged) for g in tuning.history]


def test_a_campaign_yielded_in_its_tuning_and_in_its_samples_resumes_each_time_to_the_result_of_one_never_stopped(
        stores, monkeypatch):
    campaigns = CampaignStore(stores.db)
    simulated = []  # the tuning's rows of gains simulated
    simulate = tuning_runner._Run._simulated
    monkeypatch.setattr(tuning_runner._Run, "_simulated",
                        lambda run, genes: simulated.append(len(genes)) or simulate(run, genes))
    whole_job, whole_id = _submitted(stores, {**CAMPAIGN, "name": "never stopped"})
    assert _attempt(stores, whole_job) == "succeeded"
    whole_rows, simulated[:] = sum(simulated), []

    draws = itertools.count(CAMPAIGN["seed"])  # the campaign's seed first: a second draw would change the samples
    monkeypatch.setattr(robust, "fresh_seed", lambda: next(draws))
    job, campaign_id = _submitted(stores, {k: v for k, v in CAMPAIGN.items() if k != "seed"} | {"name": "yields"})
    monkeypatch.setattr(turns, "YIELD_CHECK_SECONDS", 0.0)
    monkeypatch.setattr(runner, "CHUNK_SECONDS", 0.005)  # chunks after the first of a few samples, on any machine
    monkeypatch.setattr(tuning_runner, "CHECK_SECONDS", 1e9)  # a tuning's batch in one chunk: one poll a generation
    polls = Counter()

    def yield_at_the_second_poll_of_each_phase(self, lease):
        phase = "tuning" if campaigns.get(campaign_id).tuning_id is None else "samples"
        polls[phase] += 1
        return polls[phase] == 2

    monkeypatch.setattr(JobStore, "should_yield", yield_at_the_second_poll_of_each_phase)
    assert _attempt(stores, job) == "yielded"  # after its tuning's second generation
    in_tuning = stores.jobs.checkpoint(job)
    assert (in_tuning["phase"], in_tuning["seed"], in_tuning["generations"]) == ("tuning", CAMPAIGN["seed"], 2)
    _queued_again(stores, job)
    tuning_id = in_tuning["tuning_id"]
    stored_first = stores.tunings.get(tuning_id).history
    assert [g.generation for g in stored_first] == [0, 1]

    assert _attempt(stores, job) == "yielded"  # its tuning finished, in its samples
    in_samples = stores.jobs.checkpoint(job)
    assert in_samples["phase"] == "samples" and in_samples["tuning_id"] == tuning_id
    assert 0 < in_samples["samples"] < CAMPAIGN["samples"]
    _queued_again(stores, job)
    assert _attempt(stores, job) == "succeeded"
    assert polls["tuning"] == 2 + 3  # the resumed attempt polls after each replayed generation too
    assert sum(simulated) == whole_rows > 0  # the generations replayed, not simulated again

    done, whole = campaigns.get(campaign_id), campaigns.get(whole_id)
    tuning, whole_tuning = stores.tunings.get(tuning_id), stores.tunings.get(whole.tuning_id)
    assert done.tuning_id == tuning_id  # the tuning the first attempt started, continued
    assert tuning.history[:2] == stored_first  # the generations stored before the yield, kept as they were
    assert _scores(tuning) == _scores(whole_tuning) and [g.generation for g in tuning.history] == [0, 1, 2]
    assert (tuning.best_gains, tuning.best_objective, tuning.seed) == (
        whole_tuning.best_gains, whole_tuning.best_objective, whole_tuning.seed)
    assert {k: v for k, v in tuning.result.items() if k != "elapsed"} == {
        k: v for k, v in whole_tuning.result.items() if k != "elapsed"}
    events = stores.jobs.events_after(job, limit=10_000)
    assert [e.data["generation"] for e in events if e.event == "generation"] == [0, 1, 2]  # each sent once
    assert done.spec["seed"] == CAMPAIGN["seed"]
    assert done.done == done.total == whole.total
    assert done.spec["controllers"] == whole.spec["controllers"]
    assert done.summary == whole.summary
    assert campaigns.count_samples(campaign_id) == CAMPAIGN["samples"]
