"""Fair by compute, against a real `wmrlab serve` with two workers: a client whose two long tunings hold both
workers yields one to another client's short job, and the yielded tuning resumes to the gains of a run never
interrupted, each generation stored and sent once; a cancel stops a tuning and a benchmark inside their batches."""

from __future__ import annotations

import json
import time

import httpx

from tests.api.live import LiveServer, wait_all
from tests.api.test_fair_share import serve
from tests.databases import fresh_database
from wmrlab.tuning import TuningSpec, run_tuning

# a few seconds each on two workers: long enough that the short job arrives while both run
TUNING = {"controller": "bsc", "population": 30, "generations": 300, "scenario": {"duration": 5.0}}


def client_at(server: LiveServer, address: str) -> httpx.Client:
    """Without auth a client is its address: two loopback addresses are two clients."""
    return httpx.Client(base_url=server.url, timeout=30, transport=httpx.HTTPTransport(local_address=address))


def wait_running(client: httpx.Client, job_ids: list[int], timeout: float = 120) -> None:
    deadline = time.monotonic() + timeout
    while any(client.get(f"/api/jobs/{j}").json()["status"] != "running" for j in job_ids):
        assert time.monotonic() < deadline, "the jobs did not start"
        time.sleep(0.02)


def events(client: httpx.Client, job_id: int) -> list[dict]:
    with client.stream("GET", f"/api/jobs/{job_id}/events", timeout=30) as response:
        text = "".join(response.iter_text())
    return [line for line in text.splitlines() if line.startswith("data:")]


def test_a_short_job_runs_while_another_client_holds_both_workers_and_the_yielded_tuning_resumes(tmp_path):
    with fresh_database("sqlite", tmp_path, migrated=False) as url:
        server = serve(url, tmp_path / "server.log", workers=2)
        try:
            with client_at(server, "127.0.0.1") as hog, client_at(server, "127.0.0.2") as victim:
                tunings = [hog.post("/api/jobs", json={"kind": "tune", "spec": {**TUNING, "seed": s}}).json()["id"]
                           for s in (1, 2)]
                wait_running(hog, tunings)
                short = victim.post("/api/jobs", json={"kind": "simulate", "scenario": {
                    "controller": "bsc", "duration": 0.01}}).json()["id"]
                (done,) = wait_all(victim, [short], timeout=120)
                assert done["status"] == "succeeded"
                states = [hog.get(f"/api/jobs/{j}").json() for j in tunings]
                assert [s["status"] for s in states].count("succeeded") == 0, "the tunings ended first"
                finished = wait_all(hog, tunings, timeout=300)
                assert [j["status"] for j in finished] == ["succeeded"] * 2
                yielded = [j for j in tunings if any("yielded its worker" in e for e in events(hog, j))]
                assert len(yielded) >= 1
                for job, seed in zip(finished, (1, 2)):
                    tuning = hog.get(f"/api/tunings/{job['tuning_id']}").json()
                    whole = run_tuning(TuningSpec.parse({**TUNING, "seed": seed}))
                    assert tuning["best_gains"] == whole.best_gains
                    assert [g["generation"] for g in tuning["history"]] == list(range(len(whole.history)))
                    assert [g["best"] for g in tuning["history"]] == [r.best for r in whole.history]
                    sent = [json.loads(e.removeprefix("data:")) for e in events(hog, job["id"])]
                    generations = [d["generation"] for d in sent if "tuning_id" in d and "generation" in d]
                    assert generations == list(range(len(whole.history)))  # each sent once, a yield or not
        finally:
            server.stop()


def test_a_cancel_stops_a_tuning_and_a_benchmark_inside_their_batches(tmp_path):
    with fresh_database("sqlite", tmp_path, migrated=False) as url:
        server = serve(url, tmp_path / "server.log", workers=2)
        try:
            with server.client() as client:
                # a batch of 3000 × 200-s simulations is many chunks of steps: the cancel is seen inside it
                tuning = client.post("/api/jobs", json={"kind": "tune", "spec": {
                    "controller": "bsc", "population": 3000, "generations": 2, "scenario": {"duration": 200.0}}}
                                     ).json()["id"]
                submitted = client.post("/api/benchmarks", json={"spec": {
                    "controllers": ["bsc"], "optimizers": ["ga"], "seeds": 1, "budget": 60000, "population": 3000,
                    "scenarios": ["eight-origin"]}}).json()
                benchmark = submitted["job"]["id"]
                wait_running(client, [tuning, benchmark])
                time.sleep(1.0)  # inside the tuning's first batch and the benchmark's first cell
                for job in (tuning, benchmark):
                    client.post(f"/api/jobs/{job}/cancel").raise_for_status()
                ended = wait_all(client, [tuning, benchmark], timeout=120)
                assert [j["status"] for j in ended] == ["cancelled"] * 2
                # no generation stored: it stopped inside its first batch, by itself or, on a loaded machine whose
                # chunk of steps outlasts the cancel's grace, ended by the dispatcher (then its result names none)
                (row,) = [t for t in client.get("/api/tunings").json()["items"] if t["job_id"] == tuning]
                assert row["generations"] == 0
                assert client.get(f"/api/benchmarks/{submitted['benchmark_id']}").json()["done"] == 0
        finally:
            server.stop()
