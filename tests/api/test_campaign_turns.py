"""Campaigns take turns on the workers, against a real `wmrlab serve` with two: a client whose two long campaigns
hold both workers yields one to another client's short job between chunks, and the yielded campaign resumes
after the samples it had done, to the summary of a run never interrupted."""

from __future__ import annotations

import json

from tests.api.live import wait_all
from tests.api.test_fair_share import serve
from tests.api.test_taking_turns import client_at, events, wait_running
from tests.databases import fresh_database
from wmrlab.campaigns import CampaignSpec, run_campaign

# several seconds each on a worker: long enough that the short job arrives while both run
CAMPAIGN = {"base": {"duration": 5.0}, "samples": 600, "vary": {"initial_pose": {"y": {"uniform": [-0.5, 0.5]}}}}


def test_a_short_job_runs_while_another_client_holds_both_workers_with_campaigns_and_the_yielded_one_resumes(
        tmp_path):
    with fresh_database("sqlite", tmp_path, migrated=False) as url:
        server = serve(url, tmp_path / "server.log", workers=2)
        try:
            with client_at(server, "127.0.0.1") as hog, client_at(server, "127.0.0.2") as victim:
                submitted = [hog.post("/api/campaigns", json={"spec": {**CAMPAIGN, "seed": s}}).json()
                             for s in (1, 2)]
                jobs = [s["job"]["id"] for s in submitted]
                wait_running(hog, jobs)
                short = victim.post("/api/jobs", json={"kind": "simulate", "scenario": {
                    "controller": "bsc", "duration": 0.01}}).json()["id"]
                (done,) = wait_all(victim, [short], timeout=120)
                assert done["status"] == "succeeded"
                assert "succeeded" not in [hog.get(f"/api/jobs/{j}").json()["status"] for j in jobs], \
                    "the campaigns ended first"
                finished = wait_all(hog, jobs, timeout=300)
                assert [j["status"] for j in finished] == ["succeeded"] * 2, finished
                yielded = [i for i, j in enumerate(jobs) if any("yielded its worker" in e for e in events(hog, j))]
                assert len(yielded) >= 1
                for i in yielded:
                    campaign = hog.get(f"/api/campaigns/{submitted[i]['campaign_id']}").json()
                    whole = run_campaign(CampaignSpec.parse({**CAMPAIGN, "seed": (1, 2)[i]}))
                    assert campaign["done"] == campaign["total"] == whole.evaluations
                    assert campaign["summary"] == json.loads(json.dumps(whole.summary()))
        finally:
            server.stop()
