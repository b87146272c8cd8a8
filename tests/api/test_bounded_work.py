"""Bounded work against a real `wmrlab serve`: a benchmark beyond the service's total budget is refused up
front with the figure, and a client whose runs reach its storage quota submits nothing more, its usage shown by
/api/usage and `wmrlab db check`."""

from __future__ import annotations

import subprocess
import sys

import httpx

from tests.api.live import wait_all
from tests.api.test_fair_share import serve
from tests.databases import fresh_database
from wmrlab.benchmark import BenchmarkSpec

SMALL_BENCHMARK = {"controllers": ["bsc"], "optimizers": ["ga", "de"], "seeds": 3, "budget": 100, "population": 10,
                   "scenarios": ["linear-origin", "circle"]}


def test_a_benchmark_beyond_the_total_budget_is_refused_with_the_figure(tmp_path):
    spec = BenchmarkSpec.parse(SMALL_BENCHMARK)
    total = sum(spec.cell_spec(*cell).work() for cell in spec.cells())  # every cell's tuning, counted apart
    with fresh_database("sqlite", tmp_path, migrated=False) as url:
        server = serve(url, tmp_path / "server.log", env={"WMRLAB_MAX_BENCHMARK_WORK": str(total - 1)})
        try:
            with httpx.Client(base_url=server.url, timeout=60) as client:
                refused = client.post("/api/benchmarks", json={"spec": SMALL_BENCHMARK})
                accepted = client.post("/api/benchmarks", json={"spec": {**SMALL_BENCHMARK, "seeds": 2}})
        finally:
            server.stop()
    assert refused.status_code == 422
    (error,) = refused.json()["detail"]
    assert error["field"] == "spec.seeds" and error["value"] == 3
    assert f"{total:,} simulated steps" in error["message"] and f"{total - 1:,}" in error["message"]
    assert "WMRLAB_MAX_BENCHMARK_WORK" in error["message"]
    assert accepted.status_code == 202


def test_a_client_at_its_storage_quota_is_refused_and_sees_its_usage(tmp_path):
    with fresh_database("sqlite", tmp_path, migrated=False) as url:
        server = serve(url, tmp_path / "server.log", workers=1, env={"WMRLAB_SERIES_QUOTA_BYTES": "1000"})
        try:
            with httpx.Client(base_url=server.url, timeout=60) as client, httpx.Client(
                    base_url=server.url, timeout=60, transport=httpx.HTTPTransport(local_address="127.0.0.2")) as other:
                assert client.get("/api/usage").json()["series_bytes"] == 0
                job = client.post("/api/jobs", json={"kind": "simulate", "scenario": {
                    "controller": "bsc", "duration": 1.0}}).json()
                (done,) = wait_all(client, [job["id"]])
                assert done["status"] == "succeeded"
                usage = client.get("/api/usage").json()
                refused = client.post("/api/jobs", json={"kind": "simulate", "scenario": {
                    "controller": "bsc", "duration": 0.5}})
                others = other.post("/api/jobs", json={"kind": "simulate", "scenario": {
                    "controller": "bsc", "duration": 0.5}})
        finally:
            server.stop()
        check = subprocess.run([sys.executable, "-m", "wmrlab.cli.main", "db", "check", "--db", url],
                               capture_output=True, text=True)
    assert usage["client"] == "address:127.0.0.1" and usage["runs"] == 1 and usage["series_quota_bytes"] == 1000
    assert usage["series_bytes"] > 1000
    assert refused.status_code == 507
    (error,) = refused.json()["detail"]
    assert f"{usage['series_bytes']:,} bytes" in error["message"] and "1,000" in error["message"]
    assert others.status_code == 202
    assert check.returncode == 0, check.stderr
    assert f"address:127.0.0.1: 1 runs, {usage['series_bytes']:,} bytes of series" in check.stdout
