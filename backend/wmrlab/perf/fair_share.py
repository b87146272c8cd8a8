"""Fair-share and bounded-work figures of a real `wmrlab serve` on loopback (part of `--only reliability`).

- A victim's 0.01-s job while another client's two long tunings hold both workers, against the same job on the
  idle server: the hog yields a worker at its next chunk of steps (target ≤ 2 s).
- Cancel latency of each job kind, each cancelled while it computes a large batch, cell or chunk: the seconds
  from the cancel request until the job reads cancelled (target ≤ 2 s); as the first job of its kind (its pool
  process may still load its loops) and once small jobs of the kind loaded them in both pool processes.
- Forged clients: 200 submissions, each with an X-Forwarded-For of its own, on a server with no trusted proxy
  and a queue cap of 5; and 30 concurrent submissions of one client at that cap. Accepted beyond the cap: 0.

The clients are loopback addresses (127.0.0.1, 127.0.0.2): without tokens, a client is its address.
"""

from __future__ import annotations

import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import httpx

from wmrlab.core import controllers
from wmrlab.perf.service import _Server

THESIS = [c.name for c in controllers.thesis()]  # BSC, BSC+PID, BSC+NPID
BSC = THESIS[0]

FINISHED = ("succeeded", "failed", "cancelled")
QUEUE_CAP = 5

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


def _client(server: _Server, address: str) -> httpx.Client:
    return httpx.Client(base_url=server.url, timeout=60, transport=httpx.HTTPTransport(local_address=address))


def _status(client: httpx.Client, job_id: int) -> str:
    return client.get(f"/api/jobs/{job_id}").json()["status"]


def _wait(client: httpx.Client, job_id: int, states=FINISHED, timeout: float = 600) -> str:
    deadline = time.monotonic() + timeout
    while (status := _status(client, job_id)) not in states:
        if time.monotonic() > deadline:
            raise RuntimeError(f"job {job_id} still {status} after {timeout} s")
        time.sleep(0.01)
    return status


def _job_id(answer: httpx.Response) -> int:
    answer.raise_for_status()
    body = answer.json()
    return body["job"]["id"] if "job" in body else body["id"]


def _short_job(client: httpx.Client) -> float:
    start = time.perf_counter()
    job = _job_id(client.post("/api/jobs", json={"kind": "simulate", "scenario": {
        "controller": BSC, "duration": 0.01, "initial_pose": [round(time.time() % 1, 6), 0, 0]}}))
    if _wait(client, job) != "succeeded":
        raise RuntimeError(f"the short job {job} did not succeed")
    return time.perf_counter() - start


def victim_behind_tunings(server: _Server) -> tuple[float, float]:
    """(the victim's short job behind two long tunings of another client, the same on the idle server)."""
    tuning = {"kind": "tune", "spec": {"controller": BSC, "population": 30, "generations": 2000,
                                       "scenario": {"duration": 3.0}}}
    with _client(server, "127.0.0.1") as hog, _client(server, "127.0.0.2") as victim:
        for _ in range(2):  # each pool process loads the loops at its first job
            _short_job(victim)
        idle = min(_short_job(victim) for _ in range(3))
        long = [_job_id(hog.post("/api/jobs", json={**tuning, "spec": {**tuning["spec"], "seed": s}}))
                for s in (1, 2)]
        for job in long:
            _wait(hog, job, ("running",))
        time.sleep(1.0)
        behind = _short_job(victim)
        for job in long:
            hog.post(f"/api/jobs/{job}/cancel")
        for job in long:
            _wait(hog, job)
    return behind, idle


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
    jobs = [_job_id(client.post(route, json=_varied(body, i))) for i in range(2)]
    for job in jobs:
        _wait(client, job)


def _varied(body: dict, i: int) -> dict:
    """`body` made a job of its own (a simulation with the same scenario would reuse the first one's run)."""
    if "scenario" in body:
        return {**body, "scenario": {**body["scenario"], "initial_pose": [0.01 * i, 0.0, 0.0]}}
    return {**body, "name": f"warm {i}"}


def cancel_latency(server: _Server, warm: bool = False) -> dict[str, float]:
    """Seconds from the cancel request until the job reads cancelled, for each job kind; with `warm`, after
    small jobs of that kind loaded its loops in both pool processes (else the first one may still load them)."""
    out = {}
    with _client(server, "127.0.0.1") as client:
        for kind, (route, body) in CANCELLED_JOBS.items():
            if warm:
                _warm(client, kind, route)
            job = _job_id(client.post(route, json=body))
            _wait(client, job, ("running",))
            time.sleep(1.5)  # well inside its first batch, cell or chunk
            start = time.perf_counter()
            client.post(f"/api/jobs/{job}/cancel").raise_for_status()
            status = _wait(client, job, timeout=600)
            out[kind] = time.perf_counter() - start
            if status != "cancelled":
                raise RuntimeError(f"the {kind} job {job} ended {status}")
    return out


def forged_floods(server: _Server) -> tuple[int, int]:
    """(submissions accepted of 30 concurrent ones of one client, of 200 forged ones of another), cap 5 each."""
    with _client(server, "127.0.0.2") as honest, ThreadPoolExecutor(30) as pool:
        answers = list(pool.map(lambda i: honest.post("/api/jobs", json=_queued(i)), range(30)))
    concurrent = sum(a.status_code == 202 for a in answers)
    with _client(server, "127.0.0.1") as forger:
        forged = sum(forger.post("/api/jobs", json=_queued(i), headers={"X-Forwarded-For": f"10.{i}.0.1"})
                     .status_code == 202 for i in range(200))
    return concurrent, forged


def _queued(i: int) -> dict:
    return {"kind": "simulate", "scenario": {"controller": BSC, "duration": 0.1, "initial_pose": [i, 0, 0]}}


def figures() -> list[dict]:
    with tempfile.TemporaryDirectory(prefix="wmrlab-bench-fair-share-") as directory:
        server = _Server(f"sqlite:///{Path(directory) / 'bench.sqlite'}", Path(directory), workers=2)
        try:
            behind, idle = victim_behind_tunings(server)
            cancels = cancel_latency(server)
            warm_cancels = cancel_latency(server, warm=True)
        finally:
            server.stop()
    with tempfile.TemporaryDirectory(prefix="wmrlab-bench-forged-") as directory:
        server = _Server(f"sqlite:///{Path(directory) / 'bench.sqlite'}", Path(directory), workers=0,
                         env={"WMRLAB_MAX_QUEUED_PER_CLIENT": str(QUEUE_CAP)})
        try:
            concurrent, forged = forged_floods(server)
        finally:
            server.stop()
    return [
        {"name": "victim's 0.01-s job behind another client's two long tunings", "value": round(behind, 3),
         "unit": "s", "baseline": round(idle, 3), "ratio": round(behind / idle, 1),
         "note": "target ≤ 2 s; 2 workers, both held by 30 × 2000-generation tunings of one client; baseline: the "
                 "same job on the idle server, best of 3"},
        *({"name": f"cancel latency: {kind}", "value": round(seconds, 2), "unit": "s",
           "note": "target ≤ 2 s; from the cancel request to the job reading cancelled, cancelled 1.5 s into its "
                   "first batch, cell or chunk"}
          for kind, seconds in cancels.items()),
        *({"name": f"cancel latency, loops loaded: {kind}", "value": round(seconds, 2), "unit": "s",
           "note": "target ≤ 2 s; the same, after two small jobs of its kind loaded its loops in both pool "
                   "processes"}
          for kind, seconds in warm_cancels.items()),
        {"name": f"30 concurrent submissions of one client at a queue cap of {QUEUE_CAP}: accepted",
         "value": concurrent, "unit": "jobs", "note": f"target: {QUEUE_CAP}"},
        {"name": f"200 submissions with forged X-Forwarded-For clients, cap {QUEUE_CAP}: accepted", "value": forged,
         "unit": "jobs", "note": f"target: {QUEUE_CAP}; no --trusted-proxy: every one is the peer's own client, "
                                 "refused past its cap"},
    ]
