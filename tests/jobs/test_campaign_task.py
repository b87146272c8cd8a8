"""The campaign task on a real process pool: stored samples against the campaign run directly, progress events,
cancellation, retries, worst runs and robust tuning."""

from __future__ import annotations

import pytest

from tests.jobs.helpers import wait_for
from wmrlab.campaigns import CampaignSpec, run_campaign
from wmrlab.campaigns.result_arrays import ResultArrays
from wmrlab.core import simulate
from wmrlab.db.repositories.campaigns import CampaignStore
from wmrlab.jobs.campaign_submission import campaign_payload, campaign_spec, submit_campaign
from wmrlab.jobs.dispatcher import Dispatcher
from wmrlab.jobs.local_pool import LocalPoolExecutor
from wmrlab.jobs.submission import Labels
from wmrlab.scenario import ScenarioSpec, SpecValidationError

CAMPAIGN = {
    "name": "jobs", "base": {"duration": 1.0}, "samples": 6, "seed": 21,
    "vary": {"disturbance": {"amplitude": {"values": [0.0, 10.0]}}, "initial_pose": {"y": {"uniform": [-0.5, 0.5]}}},
}


@pytest.fixture
def dispatcher(stores, settings):
    d = Dispatcher(stores.db, LocalPoolExecutor(1, 1), settings).start()
    yield d
    d.stop(grace=0)


def _submit(stores, data: dict, tune: bool = False, **labels):
    spec = campaign_spec(data, stores.tunings, tune)
    job, campaign_id, _ = submit_campaign(stores.jobs, stores.runs, CampaignStore(stores.db), spec,
                                          campaign_payload(spec, Labels(**labels), tune), max_attempts=3)
    return job, campaign_id


def _stored_arrays(stores, campaign_id: int) -> ResultArrays:
    campaigns = CampaignStore(stores.db)
    record = campaigns.get(campaign_id)
    return ResultArrays.from_records(record.layout, campaigns.samples(campaign_id), campaigns.metrics(campaign_id))


def test_a_campaign_stores_what_running_it_directly_computes(stores, dispatcher):
    job, campaign_id = _submit(stores, CAMPAIGN, name="mine")
    assert CampaignStore(stores.db).get(campaign_id).status == "queued"  # visible before it runs
    done = wait_for(stores, job.id)
    assert done.status == "succeeded", done.error
    assert done.result["campaign_id"] == campaign_id
    record = CampaignStore(stores.db).get(campaign_id)
    assert (record.status, record.done, record.total, record.name) == ("succeeded", 36, 36, "mine")
    direct = run_campaign(CampaignSpec.parse(CAMPAIGN))
    stored = _stored_arrays(stores, campaign_id)
    assert (stored.parameters == direct.arrays.parameters).all()
    assert (stored.metrics == direct.arrays.metrics).all()
    assert record.summary == direct.summary()
    events = stores.jobs.events_after(job.id)
    progress = [e.data for e in events if e.event == "progress"]
    assert progress and progress[-1]["done"] == progress[-1]["total"] == 36
    slots = len(record.layout["labels"])  # every controller on every sample
    assert progress[-1]["samples"] == progress[-1]["total_samples"] == 36 // slots == stored.samples
    assert all(p["campaign_id"] == campaign_id for p in progress) and events[-1].event == "end"


def test_the_worst_samples_are_stored_as_full_runs(stores, dispatcher):
    job, campaign_id = _submit(stores, {**CAMPAIGN, "worst_runs": 1, "controllers": [{"controller": "bsc"}]})
    done = wait_for(stores, job.id)
    assert done.status == "succeeded", done.error
    (run,) = stores.runs.get_many(done.run_ids)
    summary = CampaignStore(stores.db).get(campaign_id).summary
    worst = summary["controllers"][0]["worst"][0]
    assert run.metrics["rms_epose"] == pytest.approx(worst["value"], rel=1e-12)
    assert f"campaign-{campaign_id}" in run.tags and run.disturbance_amplitude == 10.0
    assert run.initial_pose[1] == worst["parameters"]["initial_pose.y"]
    channels, series = stores.runs.series(run.id)
    assert series.shape[0] == 1001


def test_cancel_stops_between_chunks_and_stores_no_samples(stores, dispatcher):
    long = {**CAMPAIGN, "base": {"duration": 20.0}, "samples": 400}
    job, campaign_id = _submit(stores, long)
    wait_for(stores, job.id, until=lambda j: j.progress > 0)
    stores.jobs.request_cancel(job.id)
    done = wait_for(stores, job.id)
    assert done.status == "cancelled"
    record = CampaignStore(stores.db).get(campaign_id)
    assert record.status == "cancelled" and 0 < record.done < record.total
    assert CampaignStore(stores.db).count_samples(campaign_id) == 0


def test_a_retried_attempt_starts_over_and_stores_once(stores, dispatcher, settings):
    job, campaign_id = _submit(stores, CAMPAIGN)
    first = wait_for(stores, job.id)
    assert first.status == "succeeded"
    # replay the job as a second attempt would: same row, samples replaced, not doubled
    from wmrlab.db.records import Lease
    from wmrlab.jobs.context import TaskContext
    from wmrlab.jobs.tasks.campaign import campaign_task

    with stores.db.write() as session:
        from wmrlab.db.models import Job

        row = session.get(Job, job.id)
        row.status, row.lease_owner, row.attempts = "running", "test", 2
    assert campaign_task(stores.jobs.get(job.id).payload, TaskContext(stores.db, Lease(job.id, "test", 2))) == \
        "succeeded"
    assert CampaignStore(stores.db).count_samples(campaign_id) == 12
    assert CampaignStore(stores.db).by_job(job.id).id == campaign_id


def test_robust_tuning_in_the_job_stores_a_tuning_and_the_tuned_controller(stores, dispatcher):
    data = {**CAMPAIGN, "controllers": [{"controller": "bsc"}],
            "tuning": {"controller": "bsc", "samples": 3, "population": 4, "generations": 2, "seed": 3}}
    job, campaign_id = _submit(stores, data, tune=True)
    done = wait_for(stores, job.id)
    assert done.status == "succeeded", done.error
    record = CampaignStore(stores.db).get(campaign_id)
    tuning = stores.tunings.get(record.tuning_id)
    assert [g.generation for g in tuning.history] == [0, 1, 2]
    assert record.layout["labels"] == ["BSC", "BSC (robust mean)"]
    assert record.spec["controllers"][1]["gains"] == pytest.approx(tuning.best_gains)
    assert record.total == record.done == 24
    events = [e.event for e in stores.jobs.events_after(job.id)]
    assert events.count("generation") == 3 and "progress" in events


def test_bad_requests_name_the_spec_field_and_queue_nothing(stores):
    with pytest.raises(SpecValidationError) as info:
        campaign_spec({**CAMPAIGN, "samples": 0}, stores.tunings)
    assert info.value.errors[0]["field"] == "spec.samples"
    with pytest.raises(SpecValidationError) as info:
        campaign_spec({**CAMPAIGN, "controllers": [{"controller": "bsc", "tuning": 99}]}, stores.tunings)
    assert info.value.errors[0] == {"field": "spec.controllers.0.tuning", "value": 99,
                                    "message": "no tuning 99 is stored"}
    with pytest.raises(SpecValidationError, match="no `tuning` table"):
        campaign_spec(CAMPAIGN, stores.tunings, tune=True)
    assert stores.jobs.list()[1] == 0


def test_a_seedless_request_is_given_a_seed_that_the_payload_keeps(stores):
    spec = campaign_spec({**CAMPAIGN, "seed": None}, stores.tunings)
    payload = campaign_payload(spec, Labels())
    assert payload["spec"]["seed"] == spec.seed is not None
    sample = run_campaign(CampaignSpec.parse(payload["spec"]))
    again = run_campaign(spec)
    assert (sample.arrays.metrics == again.arrays.metrics).all()
    scenario = ScenarioSpec.parse(sample.scenario(0, 0))
    assert simulate(scenario.to_setup()).metrics.as_dict() == sample.arrays.sample_metrics(0, 0)


def test_the_worst_runs_are_written_one_at_a_time_and_a_retry_finds_them_in_their_slots(stores):
    from wmrlab.db.models import Job
    from wmrlab.jobs.context import TaskContext
    from wmrlab.jobs.tasks.campaign import campaign_task

    class CountingWrites(TaskContext):
        """Counts the runs each write transaction adds."""

        def __init__(self, *args):
            super().__init__(*args)
            self.added: list[int] = []

        def write(self, action):
            before = self.runs.list()[1]
            out = super().write(action)
            self.added.append(self.runs.list()[1] - before)
            return out

    spec = {**CAMPAIGN, "worst_runs": 2, "controllers": [{"controller": "bsc"}, {"controller": "bsc_pid"}]}
    job, _ = _submit(stores, spec)
    (claimed,) = stores.jobs.claim("test", 1, lease_seconds=60)
    ctx = CountingWrites(stores.db, claimed.lease)
    assert campaign_task(stores.jobs.get(job.id).payload, ctx) == "succeeded"
    first = stores.jobs.get(job.id)
    assert len(first.run_ids) == 4 and stores.runs.list()[1] == 4
    assert sorted(ctx.added, reverse=True)[:5] == [1, 1, 1, 1, 0]  # four writes of one run each
    assert ctx.added[-1] == 0  # the job's last write stores the campaign, the runs are stored already
    assert first.result["reused_run_ids"] == []
    # a second attempt (the first one's lease lost after its runs were written) finds them in their slots
    with stores.db.write() as session:
        row = session.get(Job, job.id)
        row.status, row.lease_owner, row.attempts = "running", "test", 2
    from wmrlab.db.records import Lease

    assert campaign_task(first.payload, TaskContext(stores.db, Lease(job.id, "test", 2))) == "succeeded"
    assert stores.jobs.get(job.id).run_ids == first.run_ids and stores.runs.list()[1] == 4


def test_a_campaign_on_the_machine_stores_its_realism_metrics(stores, dispatcher):
    machine = {"name": "machine", "base": {"duration": 0.5, "trajectory": {"type": "linear", "vx": 0.3, "vy": 0.4},
                                           "robot": "thesis", "actuator": {"type": "dc_motor"},
                                           "control": {"rate": 100.0}},
               "controllers": [{"controller": "bsc_npid"}], "vary": {"control": {"rate": {"values": [50.0, 200.0]}}}}
    job, campaign_id = _submit(stores, machine)
    done = wait_for(stores, job.id)
    assert done.status == "succeeded", done.error
    direct = run_campaign(CampaignSpec.parse(machine))
    stored = _stored_arrays(stores, campaign_id)
    assert stored.realistic and (stored.metrics == direct.arrays.metrics).all()
    assert stored.sample_metrics(0, 1)["peak_current"] == direct.arrays.sample_metrics(0, 1)["peak_current"] > 0
    summary = CampaignStore(stores.db).get(campaign_id).summary
    assert summary == direct.summary() and "electrical_energy" in summary["controllers"][0]["statistics"]
