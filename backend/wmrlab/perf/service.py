"""Figures of the service, measured against a real `wmrlab serve` on a temporary SQLite file.

- A 10-s simulation submitted over HTTP until it is `succeeded` with its run stored (p50, p95 over the jobs,
  on a warm server); baseline: the same simulation plus packing its series, called in this process.
- A page of 50 out of 10,000 stored runs sorted by a metric, over HTTP; baseline: the repository's query
  in this process against the same database.
- Throughput of a burst of simulation jobs through the pool.
- The first run on a machine, beside these warm figures (`wmrlab.perf.cold_start`).

Ratios are value / baseline (the service's overhead factor over the bare computation or query).
"""

from __future__ import annotations

import os
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import httpx
import numpy as np

from wmrlab.core import controllers
from wmrlab.core.controllers import bsc_npid

SIMULATION = {"controller": bsc_npid.CONTROLLER.name, "duration": 10.0}
FINISHED = ("succeeded", "failed", "cancelled")


class _Server:
    def __init__(self, db_url: str, directory: Path, workers: int, env: dict[str, str] | None = None):
        with socket.socket() as s:
            s.bind(("127.0.0.1", 0))
            self.port = s.getsockname()[1]
        self.url = f"http://127.0.0.1:{self.port}"
        extra, env = env or {}, {k: v for k, v in os.environ.items() if not k.startswith("WMRLAB_")}
        env.update(WMRLAB_DATABASE_URL=db_url, WMRLAB_LOG_LEVEL="warning", **extra)
        self._log = open(directory / "server.log", "wb")
        self.process = subprocess.Popen(
            [sys.executable, "-c", "from wmrlab.cli.main import main; main()", "serve", "--port", str(self.port),
             "--workers", str(workers), "--auth", "off"], env=env, stdout=self._log, stderr=subprocess.STDOUT,
            start_new_session=True)
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            try:
                if httpx.get(f"{self.url}/api/health", timeout=1).status_code == 200:
                    return
            except httpx.HTTPError:
                time.sleep(0.1)
        self.stop()
        raise RuntimeError(f"the server did not start; see {directory / 'server.log'}")

    def stop(self) -> None:
        if self.process.poll() is None:
            self.process.send_signal(signal.SIGTERM)
            try:
                self.process.wait(timeout=30)
            except subprocess.TimeoutExpired:
                os.killpg(self.process.pid, signal.SIGKILL)
                self.process.wait()
        self._log.close()


def _submit_and_wait(client: httpx.Client, scenario: dict, poll: float = 0.002) -> tuple[float, dict]:
    start = time.perf_counter()
    job = client.post("/api/jobs", json={"kind": "simulate", "scenario": scenario}).json()
    while job["status"] not in FINISHED:
        time.sleep(poll)
        job = client.get(f"/api/jobs/{job['id']}").json()
    elapsed = time.perf_counter() - start
    if job["status"] != "succeeded" or not job["run_ids"]:
        raise RuntimeError(f"job {job['id']} ended {job['status']}: {job['error']}")
    return elapsed, job


def _percentile(values: list[float], q: float) -> float:
    return float(np.percentile(values, q))


def simulate_and_pack_seconds(scenario: dict, repeats: int) -> float:
    """Median in-process time to simulate `scenario` and pack its series for storage (after a warm-up):
    the computation a simulation job does, without queue or database."""
    from wmrlab.core import simulate
    from wmrlab.db import series
    from wmrlab.scenario import ScenarioSpec

    setup = ScenarioSpec.parse(scenario).to_setup()
    simulate(setup)
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        series.pack(simulate(setup).series)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def _store_runs(db_url: str, count: int, template: dict) -> None:
    """`count` runs with the template's scenario and random metrics, in one transaction (no series)."""
    from wmrlab.db.engine import connect
    from wmrlab.db.records import RUN_METRICS, NewRun
    from wmrlab.db.repositories import RunStore

    store = RunStore(connect(db_url))
    rng = np.random.default_rng(1)
    names = [c.name for c in controllers.thesis()]
    with store.db.write() as session:
        for i in range(count):
            metrics = {m: float(v) for m, v in zip(RUN_METRICS, rng.lognormal(size=len(RUN_METRICS)))}
            metrics.update(diverged=False, diverged_at=None, samples=10001)
            store.add(session, None, NewRun(
                slot=0, controller=names[i % len(names)], content_hash=f"{i:064x}", scenario_hash=template["hash"],
                scenario_body=template["body"], scenario=template["scenario"], gains=template["gains"],
                metrics=metrics, series=None, series_shape=None, series_channels=None, series_encoding=None,
                provenance={"benchmark": True}, name=f"run {i}", tags=["bench"] if i % 2 else []))


def _listing(client: httpx.Client, db_url: str, repeats: int) -> tuple[list[float], list[float]]:
    from wmrlab.db.engine import connect
    from wmrlab.db.repositories import RunFilter, RunStore

    store = RunStore(connect(db_url))
    http, query = [], []
    for i in range(repeats):
        sort = ("rms_epose", "-itae", "settling_time")[i % 3]
        offset = (i * 997) % 9950
        start = time.perf_counter()
        page = client.get("/api/runs", params={"sort": sort, "limit": 50, "offset": offset}).json()
        http.append(time.perf_counter() - start)
        if len(page["items"]) != 50:
            raise RuntimeError(f"listing returned {len(page['items'])} runs")
        start = time.perf_counter()
        store.list(RunFilter(), sort=sort, limit=50, offset=offset)
        query.append(time.perf_counter() - start)
    return http, query


def figures(quick: bool = False) -> list[dict]:
    jobs = 20 if quick else 50
    burst = 40 if quick else 200
    listed_runs = 10_000
    out = []
    with tempfile.TemporaryDirectory(prefix="wmrlab-bench-") as directory:
        db_url = f"sqlite:///{Path(directory) / 'bench.sqlite'}"
        server = _Server(db_url, Path(directory), workers=os.cpu_count() or 1)
        try:
            with httpx.Client(base_url=server.url, timeout=60) as client:
                for i in range(5):  # warm: pool processes, connections, first-use imports
                    _submit_and_wait(client, {**SIMULATION, "initial_pose": [0.0, 0.0, 0.01 * i]})
                latencies = [_submit_and_wait(client, {**SIMULATION, "initial_pose": [0.001 * (i + 1), 0.0, 0.0]})[0]
                             for i in range(jobs)]
                direct = simulate_and_pack_seconds(SIMULATION, 5)
                p50, p95 = _percentile(latencies, 50), _percentile(latencies, 95)
                out.append({"name": f"service: 10-s simulation over HTTP to stored run, p50 of {jobs} jobs",
                            "value": p50 * 1e3, "unit": "ms", "baseline": direct * 1e3, "ratio": p50 / direct,
                            "note": "target <= 100 ms; baseline: simulate + pack in-process"})
                out.append({"name": f"service: 10-s simulation over HTTP to stored run, p95 of {jobs} jobs",
                            "value": p95 * 1e3, "unit": "ms", "baseline": direct * 1e3, "ratio": p95 / direct})

                start = time.perf_counter()
                ids = [client.post("/api/jobs", json={"kind": "simulate", "scenario": {
                    **SIMULATION, "initial_pose": [1.0, 0.001 * i, 0.0]}}).json()["id"] for i in range(burst)]
                pending = set(ids)
                while pending:
                    page = client.get("/api/jobs", params={"status": "succeeded", "limit": 500}).json()
                    pending -= {j["id"] for j in page["items"]}
                    if pending:
                        time.sleep(0.02)
                elapsed = time.perf_counter() - start
                out.append({"name": f"service: burst of {burst} 10-s simulations through the pool",
                            "value": burst / elapsed, "unit": "jobs/s", "baseline": 1.0 / direct,
                            "ratio": (burst / elapsed) * direct,
                            "note": f"{os.cpu_count()} pool processes; baseline: 1/(one in-process simulation)"})

                template_run = client.get(f"/api/runs/{client.get('/api/runs').json()['items'][0]['id']}").json()
                template = {"hash": template_run["scenario_hash"], "scenario": template_run["scenario"],
                            "gains": template_run["gains"],
                            "body": {k: v for k, v in template_run["scenario"].items()
                                     if k not in ("controller", "gains", "name")}}
                stored = client.get("/api/runs").json()["total"]
                _store_runs(db_url, listed_runs - stored, template)
                total = client.get("/api/runs").json()["total"]
                http, query = _listing(client, db_url, 15 if quick else 45)
                p50 = _percentile(http, 50)
                out.append({"name": f"service: page of 50 of {total} runs sorted by a metric, p50",
                            "value": p50 * 1e3, "unit": "ms", "baseline": statistics.median(query) * 1e3,
                            "ratio": p50 / statistics.median(query),
                            "note": "target <= 50 ms; baseline: the repository query in-process"})
                out.append({"name": f"service: page of 50 of {total} runs sorted by a metric, p95",
                            "value": _percentile(http, 95) * 1e3, "unit": "ms",
                            "baseline": _percentile(query, 95) * 1e3, "ratio": _percentile(http, 95) / _percentile(query, 95)})
        finally:
            server.stop()
    from wmrlab.perf.cold_start import figures as cold_start

    return cold_start(quick) + out  # the first run on a machine, beside these warm figures
