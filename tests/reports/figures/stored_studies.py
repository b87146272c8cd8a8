"""A temporary database with what the campaign and Pareto figures draw, filled the way the service fills it:
a sweep with random draws and a band, a 2-D grid, and an NSGA-II tuning, each submitted and executed
in-process by the registered tasks. Short runs and few samples: the figures' shapes, not the numbers, are under test."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from tests.reports.stored import _run_queued
from wmrlab.db import Database
from wmrlab.db.job_states import JobKind
from wmrlab.db.migrate import upgrade
from wmrlab.db.repositories import JobStore, RunStore, TuningStore
from wmrlab.db.repositories.campaigns import CampaignStore
from wmrlab.jobs.campaign_submission import campaign_payload, campaign_spec, submit_campaign
from wmrlab.jobs.submission import Labels, submit, tune_payload, tuning_spec

SWEEP = {"name": "sweep <b>", "base": {"duration": 0.5}, "samples": 3, "seed": 8,
         "vary": {"disturbance": {"amplitude": {"linspace": [0, 12, 3]}},
                  "plant": {"mass": {"within_percent": 10}}},
         "band": {"relative": 1.02}}
GRID = {"name": "grid", "base": {"duration": 0.5}, "seed": 3,
        "vary": {"disturbance": {"amplitude": {"linspace": [0, 6, 2]},
                                 "frequency": {"values": [0.5, 2.0, 4.0]}}}}
NSGA2 = {"controller": "bsc", "population": 8, "budget": 16, "seed": 4,
         "optimizer": {"type": "nsga2", "against": "peak_torque"},
         "scenario": {"duration": 0.5, "trajectory": {"type": "linear"}}}


@dataclass(frozen=True)
class Studies:
    url: str
    sweep: int  # campaign ids
    grid: int
    pareto_tuning: int


def populate_studies(path: Path) -> Studies:
    db = Database(f"sqlite:///{path}")
    upgrade(db)
    jobs, runs, campaigns = JobStore(db), RunStore(db), CampaignStore(db)

    def campaign(data: dict) -> int:
        spec = campaign_spec(data, TuningStore(db))
        _, campaign_id, _ = submit_campaign(jobs, runs, campaigns, spec, campaign_payload(spec, Labels()),
                                            max_attempts=1)
        return campaign_id

    sweep, grid = campaign(SWEEP), campaign(GRID)
    tune, _ = submit(jobs, runs, JobKind.TUNE, tune_payload(tuning_spec(NSGA2, max_work=1e12), Labels()),
                     max_attempts=1)
    _run_queued(db)
    tuning_id = jobs.get(tune.id).tuning_id
    db.dispose()
    return Studies(url=db.url, sweep=sweep, grid=grid, pareto_tuning=tuning_id)
