"""The service's first run on a machine: an empty kernel cache and an empty database, as after installing.

- From `POST /api/jobs` (one 10-s BSC+NPID simulation) to its run stored, on a server started with fresh
  `WMRLAB_KERNEL_DIR` and `NUMBA_CACHE_DIR` (target <= 15 s).
- The home page's thesis comparison (its POSTs: three controllers on two references, 6 runs) until every run is
  stored, on another such server (target <= 60 s).

Each beside the same submission on the same server once it is warm (the baseline; ratio cold / warm).
"""

from __future__ import annotations

import os
import tempfile
import time
from pathlib import Path

import httpx

from wmrlab.perf.service import FINISHED, SIMULATION, _Server


def _cold_server(directory: Path) -> _Server:
    """A server whose kernel cache and database are empty, with as many pool processes as cores."""
    env = {"WMRLAB_KERNEL_DIR": str(directory / "kernels"), "NUMBA_CACHE_DIR": str(directory / "numba")}
    return _Server(f"sqlite:///{directory / 'cold.sqlite'}", directory, workers=os.cpu_count() or 1, env=env)


def _wait_stored(client: httpx.Client, job_ids: list[int], runs: int) -> None:
    pending = set(job_ids)
    stored = 0
    while pending:
        time.sleep(0.02)
        for job_id in sorted(pending):
            job = client.get(f"/api/jobs/{job_id}").json()
            if job["status"] in FINISHED:
                if job["status"] != "succeeded":
                    raise RuntimeError(f"job {job_id} ended {job['status']}: {job['error']}")
                stored += len(job["run_ids"])
                pending.discard(job_id)
    if stored != runs:
        raise RuntimeError(f"{stored} runs stored, {runs} expected")


def _one_simulation(client: httpx.Client, x: float) -> float:
    start = time.perf_counter()
    job = client.post("/api/jobs", json={"kind": "simulate", "scenario": {**SIMULATION, "initial_pose": [x, 0, 0]}})
    _wait_stored(client, [job.json()["id"]], 1)
    return time.perf_counter() - start


def _thesis_comparison(client: httpx.Client, name: str) -> float:
    """What the home page's button does: one simulate job per reference, each with the thesis's controllers."""
    start = time.perf_counter()
    comparison = client.get("/api/home").json()["comparison"]
    ids = [client.post("/api/jobs", json={"kind": "simulate", "scenario": {**c["scenario"], "name": name},
                                          "controllers": c["controllers"], "force": True}).json()["id"]
           for c in comparison]
    _wait_stored(client, ids, sum(len(c["controllers"]) for c in comparison))
    return time.perf_counter() - start


def figures(quick: bool = False) -> list[dict]:
    out = []
    for what, measure, target in (
            ("one 10-s BSC+NPID simulation, POST to stored run", lambda c, i: _one_simulation(c, 0.01 * i), 15),
            ("the home page's thesis comparison (6 runs), POST to every run stored",
             lambda c, i: _thesis_comparison(c, f"comparison {i}"), 60)):
        load = os.getloadavg()[0]  # other work on the machine stretches the compilation
        with tempfile.TemporaryDirectory(prefix="wmrlab-cold-") as directory:
            server = _cold_server(Path(directory))
            try:
                with httpx.Client(base_url=server.url, timeout=120) as client:
                    cold = measure(client, 0)
                    warm = min(measure(client, i) for i in range(1, 2 if quick else 4))
            finally:
                server.stop()
        out.append({"name": f"service, first run (empty kernel cache and database): {what}", "value": cold,
                    "unit": "s", "baseline": warm, "ratio": cold / warm,
                    "note": f"target <= {target} s; baseline: the same on that server once warm "
                            f"({os.cpu_count()} pool processes; load average {load:.1f} when it started)"})
    return out
