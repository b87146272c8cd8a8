"""Group mean ± band: a controller's runs drawn as their mean at every instant inside ± one sample standard
deviation, checked against the stored series themselves; the same figure through the export."""

from __future__ import annotations

import numpy as np
import pytest

from tests.reports.stored import _run_queued
from wmrlab.db import Database
from wmrlab.db.job_states import JobKind
from wmrlab.db.migrate import upgrade
from wmrlab.db.repositories import JobStore, RunStore
from wmrlab.errors import SpecError
from wmrlab.jobs.submission import Labels, simulate_payload, simulation_specs, submit
from wmrlab.reports.figures.catalog import run_figures
from wmrlab.db.selection import stored_runs
from wmrlab.records.selection import RunSelection

LINEAR = {"duration": 1.0, "trajectory": {"type": "linear"}}
STARTS = ([0.0, 0.0, 0.0], [0.5, -0.3, 0.2], [-0.4, 0.6, 0.0])


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """Two controllers, each from three initial poses on one reference: two groups of three runs."""
    db = Database(f"sqlite:///{tmp_path_factory.mktemp('groups') / 'wmrlab.sqlite'}")
    upgrade(db)
    jobs, store = JobStore(db), RunStore(db)
    ids = []
    for pose in STARTS:
        payload = simulate_payload(simulation_specs({**LINEAR, "initial_pose": pose}, ["bsc", "bsc_npid"]), Labels())
        ids.append(submit(jobs, store, JobKind.SIMULATE, payload, max_attempts=1)[0].id)
    _run_queued(db)
    run_ids = [r for j in ids for r in jobs.get(j).run_ids]
    yield db, run_ids
    db.dispose()


def _series(db, run_id, channel):
    channels, values = RunStore(db).series(run_id)
    return values[:, channels.index("t")], values[:, channels.index(channel)]


def test_each_controller_is_one_mean_line_inside_its_band_of_one_sample_deviation(runs):
    db, ids = runs
    figure = run_figures(stored_runs(db, RunSelection(runs=tuple(ids))), kinds=["errors"], group="controller",
                         max_points=100_000)["errors"]
    means = [t for t in figure["data"] if t["meta"]["role"] == "run" and t["meta"]["panel"] == "e_x [m]"]
    assert len(means) == 2 and all("mean ± σ of 3 runs" in t["name"] for t in means)
    for mean in means:
        bands = [t for t in figure["data"] if t["meta"]["role"] == "band" and t["meta"]["run"] == mean["meta"]["run"]
                 and t["meta"]["panel"] == "e_x [m]"]
        assert len(bands) == 2 and bands[1]["fill"] == "tonexty"
        members = bands[0]["meta"]["members"]
        assert len(members) == 3
        t, _ = _series(db, members[0], "e_x")
        stacked = np.vstack([_series(db, m, "e_x")[1] for m in members])
        assert mean["x"] == pytest.approx(t.tolist())
        assert mean["y"] == pytest.approx(stacked.mean(axis=0).tolist(), abs=1e-12)
        sigma = stacked.std(axis=0, ddof=1)
        assert bands[1]["y"] == pytest.approx((stacked.mean(axis=0) + sigma).tolist(), abs=1e-12)
        assert bands[0]["y"] == pytest.approx((stacked.mean(axis=0) - sigma).tolist(), abs=1e-12)
    assert "group mean ± 1σ" in figure["layout"]["title"]["text"]


def test_grouping_by_scenario_keeps_each_start_apart_and_the_path_stays_per_run(runs):
    db, ids = runs
    figures = run_figures(stored_runs(db, RunSelection(runs=tuple(ids))), kinds=["path", "torques"], group="scenario")
    means = [t for t in figures["torques"]["data"] if t["meta"]["role"] == "run" and t["meta"]["panel"] == "τ_r [N·m]"]
    assert len(means) == 6 and all("mean ± σ of 1 run" in t["name"] for t in means)
    limits = [t for t in figures["torques"]["data"] if t["meta"]["role"] == "limit"]
    assert limits  # ±τ_max still drawn over the groups
    assert sorted(t["meta"]["run"] for t in figures["path"]["data"] if t["meta"]["role"] == "run") == sorted(ids)


def test_an_unknown_grouping_is_refused_naming_the_field(runs):
    db, ids = runs
    with pytest.raises(SpecError) as caught:
        run_figures(stored_runs(db, RunSelection(runs=tuple(ids))), kinds=["errors"], group="colour")
    assert caught.value.field == "group" and "controller, scenario" in str(caught.value)


def test_the_path_drawn_beside_the_groups_is_the_ungrouped_path_sample_for_sample(runs):
    db, ids = runs
    selection = RunSelection(runs=tuple(ids))
    grouped = run_figures(stored_runs(db, selection), kinds=["path", "errors"], group="controller", max_points=300)["path"]
    plain = run_figures(stored_runs(db, selection), kinds=["path"], max_points=300)["path"]
    assert grouped == plain
