"""Cancel latency of each job kind on a real `wmrlab serve` (part of `--only reliability`): the seconds from the
cancel request until the job reads cancelled (target ≤ 2 s), each job cancelled while it computes a batch, cell
or chunk far longer than that

- as the first job of its kind (its pool process may still load its loops);
- once small jobs of the kind loaded them in both pool processes;
- while it compiles its loops on a server with empty kernel caches (a pool process then polls nothing: the
  dispatcher ends the job a second after its cancel was seen and stops the process).
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

import httpx

from wmrlab.core import controllers
from wmrlab.perf.live_jobs import client_at, job_id, wait_status
from wmrlab.perf.service import _Server

THESIS = [c.name for c in controllers.thesis()]  # BSC, BSC+PID, BSC+NPID
BSC = THESIS[0]

# one batch, cell or chunk of each is far longer than the 2-s target: only a check inside it meets the target
CANCELLED_JOBS = {
    "simulate": ("/api/jobs", {"kind": "simulate", "controllers": THESIS,
                               "scenario": {"duration": 1000.0}}),
    "tune": ("/api/jobs", {"kind": "tune", "spec": {"controller": BSC, "population": 3000, "generations": 2,
                                                    "scenario": {"duration": 200.0}}}),
    "campaign": ("/api/campaigns", {"spec": {"base": {"duration": 100.0}, "samples": 2000,
                                             "vary": {"initial_pose": {"y": {"uniform": [-0.5, 0.5]}}}}}),
    "benchmark": ("/api/benchmarks", {"spec": {"controllers": [BSC], "optimizers": ["ga"], "seeds": 1,
                                               "budget": 60000, "population": 3000, "scenarios": ["eight-origin"]}}),
}

# a small job of each kind: two at once load its loops in both pool processes before the measured one
WARM_JOBS = {
    "simulate": {"kind": "simulate", "controllers": THESIS, "scenario": {"duration": 1.0}},
    "tune": {"kind": "tune", "spec": {"controller": BSC, "population": 4, "generations": 1,
                                      "scenario": {"duration": 200.0}}},
    "campaign": {"spec": {"base": {"duration": 100.0}, "samples": 2,
                          "vary": {"initial_pose": {"y": {"uniform": [-0.5, 0.5]}}}}},
    "benchmark": {"spec": {"controllers": [BSC], "optimizers": ["ga"], "seeds": 1, "budget": 10,
                           "population": 5, "scenarios": ["eight-origin"]}},
}


def _warm(client: httpx.Client, kind: str, route: str) -> None:
    body = WARM_JOBS[kind]
    jobs = [job_id(client.post(route, json=_varied(body, i))) for i in range(2)]
    for job in jobs:
        wait_status(client, job)


def _varied(body: dict, i: int) -> dict:
    """`body` made a job of its own (a simulation with the same scenario would reuse the first one's run)."""
    if "scenario" in body:
        return {**body, "scenario": {**body["scenario"], "initial_pose": [0.01 * i, 0.0, 0.0]}}
    return {**body, "name": f"warm {i}"}


def _cancelled_after(client: httpx.Client, kind: str, job: int) -> float:
    start = time.perf_counter()
    client.post(f"/api/jobs/{job}/cancel").raise_for_status()
    status = wait_status(client, job, timeout=600)
    took = time.perf_counter() - start
    if status != "cancelled":
        raise RuntimeError(f"the {kind} job {job} ended {status}")
    return took


def cancel_latency(server: _Server, warm: bool = False) -> dict[str, float]:
    """Seconds from the cancel request until the job reads cancelled, for each job kind; with `warm`, after
    small jobs of that kind loaded its loops in both pool processes (else the first one may still load them)."""
    out = {}
    with client_at(server, "127.0.0.1") as client:
        for kind, (route, body) in CANCELLED_JOBS.items():
            if warm:
                _warm(client, kind, route)
            job = job_id(client.post(route, json=body))
            wait_status(client, job, ("running",))
            time.sleep(1.5)  # well inside its first batch, cell or chunk
            out[kind] = _cancelled_after(client, kind, job)
    return out


def cancel_while_compiling(server: _Server) -> dict[str, float]:
    """The same for jobs cancelled as soon as they say that they compile their loops (empty kernel caches)."""
    out = {}
    with client_at(server, "127.0.0.1") as client:
        for kind, (route, body) in CANCELLED_JOBS.items():
            job = job_id(client.post(route, json=body))
            deadline = time.monotonic() + 600
            while client.get(f"/api/jobs/{job}").json()["compiling"] is None:
                if time.monotonic() > deadline:
                    raise RuntimeError(f"the {kind} job {job} never said that it compiles")
                time.sleep(0.01)
            out[kind] = _cancelled_after(client, kind, job)
    return out


def figures() -> list[dict]:
    with tempfile.TemporaryDirectory(prefix="wmrlab-bench-cancel-") as directory:
        server = _Server(f"sqlite:///{Path(directory) / 'bench.sqlite'}", Path(directory), workers=2)
        try:
            first = cancel_latency(server)
            warm = cancel_latency(server, warm=True)
        finally:
            server.stop()
    with tempfile.TemporaryDirectory(prefix="wmrlab-bench-cancel-cold-") as directory:
        cold = {"WMRLAB_KERNEL_DIR": str(Path(directory) / "kernels"),
                "NUMBA_CACHE_DIR": str(Path(directory) / "numba")}
        server = _Server(f"sqlite:///{Path(directory) / 'bench.sqlite'}", Path(directory), workers=2,
                         env=cold)
        try:
            compiling = cancel_while_compiling(server)
        finally:
            server.stop()
    cases = [
        ("cancel latency", first, "cancelled 1.5 s into its first batch, cell or chunk (the first job of its "
                                  "kind: its pool process may still load its loops)"),
        ("cancel latency, loops loaded", warm, "the same, after two small jobs of its kind loaded its loops in "
                                               "both pool processes"),
        ("cancel latency, compiling", compiling, "cancelled as soon as it says that it compiles its loops "
                                                 "(empty kernel caches): ended by the dispatcher, its pool "
                                                 "process stopped"),
    ]
    return [{"name": f"{name}: {kind}", "value": round(seconds, 2), "unit": "s",
             "note": f"target ≤ 2 s; from the cancel request to the job reading cancelled, {note}"}
            for name, latencies, note in cases for kind, seconds in latencies.items()]
