"""/api/benchmarks: submit, follow, read the report, download tables, open a cell's best run."""

from __future__ import annotations

import csv
import io

import pytest

from tests.api.conftest import wait_job
from wmrlab.core import simulate
from wmrlab.benchmark import BenchmarkSpec, benchmark_report, run_benchmark
from wmrlab.scenario import ScenarioSpec
from wmrlab.benchmark.suite import suite_scenario

SPEC = {"controllers": ["bsc", "bsc_npid"], "scenarios": ["linear-origin"], "optimizers": ["de", "random", "ga"],
        "budget": 20, "population": 10, "seeds": 2}


@pytest.fixture(scope="module")
def finished(client):
    response = client.post("/api/benchmarks", json={"spec": SPEC, "name": "api bench"})
    assert response.status_code == 202, response.text
    body = response.json()
    assert response.headers["location"] == f"/api/benchmarks/{body['benchmark_id']}"
    job = wait_job(client, body["job"]["id"], timeout=120)
    assert job["status"] == "succeeded", job
    return body["benchmark_id"], job


def test_the_stored_report_is_the_benchmark_run_directly(client, finished):
    benchmark_id, job = finished
    body = client.get(f"/api/benchmarks/{benchmark_id}").json()
    assert (body["status"], body["done"], body["total"], body["job_id"], body["name"]) == \
        ("succeeded", 12, 12, job["id"], "api bench")
    spec = BenchmarkSpec.parse(SPEC)
    results, _ = run_benchmark(spec)
    direct = benchmark_report(spec, results)
    medians = {(s["controller"], s["optimizer"]): s["median"] for s in direct["summaries"]}
    assert {(s["controller"], s["optimizer"]): s["median"] for s in body["report"]["summaries"]} == medians
    assert body["report"]["controller_tests"][0]["pairs"] == direct["controller_tests"][0]["pairs"]


def test_exports_are_the_command_tables(client, finished):
    benchmark_id, _ = finished
    response = client.get(f"/api/benchmarks/{benchmark_id}/export", params={"table": "leaderboard"})
    assert response.status_code == 200 and response.headers["content-type"].startswith("text/csv")
    rows = list(csv.reader(io.StringIO(response.text)))
    assert len(rows) == 1 + 6
    latex = client.get(f"/api/benchmarks/{benchmark_id}/export", params={"table": "all", "format": "latex"})
    assert latex.status_code == 200 and latex.text.count(r"\begin{table}") == 3
    bad = client.get(f"/api/benchmarks/{benchmark_id}/export", params={"format": "docx"})
    assert bad.status_code == 422 and bad.json()["detail"][0]["field"] == "format"


def test_a_cell_opens_as_its_best_run(client, finished):
    benchmark_id, _ = finished
    summary = next(s for s in client.get(f"/api/benchmarks/{benchmark_id}").json()["report"]["summaries"]
                   if s["controller"] == "bsc_npid" and s["optimizer"] == "de")
    response = client.post(f"/api/benchmarks/{benchmark_id}/best-run",
                           json={"controller": "bsc_npid", "scenario": "linear-origin", "optimizer": "de"})
    assert response.status_code == 202, response.text
    job = wait_job(client, response.json()["id"])
    assert job["status"] == "succeeded"
    run = client.get(f"/api/runs/{job['run_ids'][0]}").json()
    assert run["metrics"]["itae"] == pytest.approx(summary["best"], rel=1e-9)  # the cell's best, simulated again
    scenario = ScenarioSpec.parse({**suite_scenario("linear-origin"), "controller": "bsc_npid",
                                   "gains": summary["best_gains"]})
    assert run["metrics"]["itae"] == pytest.approx(simulate(scenario.to_setup()).metrics.itae, rel=1e-12)
    missing = client.post(f"/api/benchmarks/{benchmark_id}/best-run",
                          json={"controller": "bsc_pid", "scenario": "linear-origin", "optimizer": "de"})
    assert missing.status_code == 404


def test_bad_specs_name_the_field(client):
    response = client.post("/api/benchmarks", json={"spec": {**SPEC, "optimizers": ["pso"]}})
    assert response.status_code == 422 and response.json()["detail"][0]["field"] == "spec.optimizers.0"
    assert client.get("/api/benchmarks/999999").status_code == 404
