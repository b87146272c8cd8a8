"""The dispatcher on a real process pool and on a Dask cluster: results against the core called directly, dedupe,
failures."""

from __future__ import annotations

import numpy as np
import pytest

from wmrlab.core import simulate
from wmrlab.core.gains import gain_names
from wmrlab.jobs.dispatcher import Dispatcher
from wmrlab.scenario import ScenarioSpec
from tests.jobs.helpers import small_tuning, submit_simulation, submit_tuning, wait_for

EIGHT = {"duration": 3.0, "initial_pose": [0.5, -0.2, 0.3], "trajectory": {"type": "eight"}}


@pytest.fixture
def dispatcher(stores, settings, executor):
    d = Dispatcher(stores.db, executor, settings).start()
    yield d
    d.stop(grace=0)


def test_a_simulation_stores_what_the_core_computes(stores, dispatcher):
    job = submit_simulation(stores, {**EIGHT, "controller": "bsc_npid"}, name="n1", tags=["t"])
    dispatcher.wake()
    done = wait_for(stores, job.id)
    assert done.status == "succeeded" and len(done.run_ids) == 1
    run = stores.runs.get(done.run_ids[0])
    direct = simulate(ScenarioSpec.parse({**EIGHT, "controller": "bsc_npid"}).to_setup())
    assert run.metrics == pytest.approx({k: v for k, v in direct.metrics.as_dict().items() if k in run.metrics})
    channels, series = stores.runs.series(run.id)
    assert np.array_equal(series, direct.series)
    assert (run.name, run.tags, run.controller, run.trajectory) == ("n1", ["t"], "bsc_npid", "eight")
    assert run.provenance["job_id"] == job.id and run.provenance["content_hash"] == run.content_hash


def test_one_run_per_controller_in_the_order_given(stores, dispatcher):
    controllers = ["bsc_pid", "bsc", "bsc_npid"]
    job = submit_simulation(stores, EIGHT, controllers=controllers, gains={"bsc": {"kx": 5.0}})
    done = wait_for(stores, job.id)
    runs = stores.runs.get_many(done.run_ids)
    assert [r.controller for r in runs] == controllers
    assert runs[1].gains["kx"] == 5.0 and runs[1].gains["ky"] == pytest.approx(79.0517)
    assert set(runs[0].gains) == set(gain_names("bsc_pid"))
    assert len({r.scenario_hash for r in runs}) == 1 and len({r.content_hash for r in runs}) == 3


def test_the_same_hash_returns_the_stored_run_unless_forced(stores, dispatcher):
    scenario = {**EIGHT, "controller": "bsc"}
    first = wait_for(stores, submit_simulation(stores, scenario).id)
    again = submit_simulation(stores, {**scenario, "name": "other name"})
    assert again.status == "succeeded" and again.run_ids == first.run_ids  # answered without computing
    forced = wait_for(stores, submit_simulation(stores, scenario, force=True).id)
    assert forced.run_ids != first.run_ids
    assert stores.runs.get(forced.run_ids[0]).content_hash == stores.runs.get(first.run_ids[0]).content_hash


def test_a_failing_task_fails_its_job_with_the_reason_and_stores_nothing(stores, dispatcher):
    # a payload that no longer validates (as after an incompatible upgrade): the task raises
    job, _ = stores.jobs.submit("simulate", {"runs": [{"scenario": {"controller": "lqr"}, "content_hash": "x"}]})
    dispatcher.wake()
    done = wait_for(stores, job.id)
    assert done.status == "failed" and "controller" in done.error and done.attempts == 1
    assert stores.runs.list()[1] == 0


def test_a_tuning_stores_its_history_and_a_run_of_the_tuned_gains(stores, dispatcher):
    job = submit_tuning(stores, small_tuning(generations=3))
    done = wait_for(stores, job.id)
    assert done.status == "succeeded", done.error
    tuning = stores.tunings.get(done.tuning_id)
    assert [g.generation for g in tuning.history] == [0, 1, 2, 3]
    assert tuning.best_objective == min(g.best for g in tuning.history)
    (run,) = stores.runs.get_many(done.run_ids)
    assert run.gains == pytest.approx(tuning.best_gains) and run.tuning_id == tuning.id and "tuned" in run.tags
    assert run.metrics["itae"] == pytest.approx(tuning.best_objective, rel=1e-9)
    events = [e.event for e in stores.jobs.events_after(job.id)]
    assert events.count("generation") == 4 and events[-1] == "end"
