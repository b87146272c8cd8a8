"""/api/benchmarks beyond one benchmark: the index, a form's choices, a spec's cost before it runs, and a
benchmark on an inline scenario (a robot as built) with its findings in words and its best run."""

from __future__ import annotations

import pytest

from tests.api.conftest import wait_job
from wmrlab.benchmark.machine_suite import machine_names
from wmrlab.benchmark.suite import suite_names

MINE = {"name": "my burger", "robot": "turtlebot3_burger", "as_built": True, "duration": 1.0,
        "trajectory": {"type": "circle", "radius": 0.3, "omega": 0.4}}
SPEC = {"controllers": ["bsc", "bsc_npid"], "scenarios": [MINE], "optimizers": ["random", "de"], "budget": 10,
        "population": 5, "seeds": 2}


def test_the_choices_are_the_suites_presets_controllers_and_optimizers(client):
    body = client.get("/api/benchmarks/choices").json()
    assert body["suites"] == {"default": list(suite_names()), "machine": list(machine_names())}
    assert "preset:thesis/eight-origin-bsc_npid" in [p["name"] for p in body["presets"]]
    assert {"name": "bsc_npid", "label": "BSC+NPID"} in body["controllers"]
    assert body["default_controllers"] == ["bsc", "bsc_pid", "bsc_npid"]  # the thesis's, checked at first
    assert body["optimizers"] == ["ga", "de", "cmaes", "tpe", "random"]


def test_the_estimate_counts_the_work_and_refuses_as_a_submission_would(client):
    spec = {"controllers": ["bsc"], "scenarios": ["circle", "linear-origin"], "optimizers": ["random", "ga"],
            "budget": 20, "population": 10, "seeds": 3}
    body = client.post("/api/benchmarks/estimate", json={"spec": spec}).json()
    assert (body["tunings"], body["simulations"]) == (1 * 2 * 2 * 3, 12 * 20)
    assert body["steps"] == 12 * 20 * (round(5.0 / 0.005) + 1)  # the suite's 5 s at 5 ms
    assert body["cpu_seconds"] > 0 and [o["optimizer"] for o in body["per_optimizer"]] == ["random", "ga"]
    bad = client.post("/api/benchmarks/estimate", json={"spec": {**spec, "scenarios": ["circle", "nowhere"]}})
    assert bad.status_code == 422 and bad.json()["detail"][0]["field"] == "spec.scenarios.1"


def test_a_benchmark_on_an_inline_robot_is_listed_explained_and_opens_its_best_run(client):
    response = client.post("/api/benchmarks", json={"spec": SPEC, "name": "burger"})
    assert response.status_code == 202, response.text
    benchmark_id = response.json()["benchmark_id"]
    assert wait_job(client, response.json()["job"]["id"], timeout=120)["status"] == "succeeded"
    listed = client.get("/api/benchmarks").json()
    brief = next(b for b in listed["items"] if b["id"] == benchmark_id)
    assert (brief["scenarios"], brief["optimizers"], brief["done"], brief["total"]) == \
        (["my burger"], ["random", "de"], 8, 8)
    report = client.get(f"/api/benchmarks/{benchmark_id}").json()["report"]
    (controllers,) = [f for f in report["findings"] if f["kind"] == "controllers"]
    pair = report["controller_tests"][0]["pairs"][0]
    leader = controllers["better"]
    wins = pair["wins_a"] if leader == pair["a"] else pair["wins_b"]
    assert wins >= pair["wins_a" if leader == pair["b"] else "wins_b"]  # named first: lower on more tunings
    assert controllers["text"].startswith("On my burger, ") and f" in {wins} of 4 tunings " in controllers["text"]
    run = client.post(f"/api/benchmarks/{benchmark_id}/best-run",
                      json={"controller": "bsc_npid", "scenario": "my burger", "optimizer": "de"})
    job = wait_job(client, run.json()["id"])
    stored = client.get(f"/api/runs/{job['run_ids'][0]}").json()
    summary = next(s for s in report["summaries"] if (s["controller"], s["optimizer"]) == ("bsc_npid", "de"))
    assert stored["metrics"]["itae"] == pytest.approx(summary["best"], rel=1e-9)
    assert stored["scenario"]["robot_preset"] == "turtlebot3_burger"
