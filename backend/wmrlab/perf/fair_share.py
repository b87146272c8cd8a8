"""Fair-share and bounded-work figures of a real `wmrlab serve` on loopback (part of `--only reliability`).

- A victim's 0.01-s job while another client's two long tunings hold both workers, against the same job on the
  idle server: the hog yields a worker at its next chunk of steps (target ≤ 2 s); the same behind two long
  campaigns, which yield between chunks.
- Cancel latency of each job kind (`wmrlab.perf.cancel_latency`).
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

from wmrlab.perf import cancel_latency
from wmrlab.perf.cancel_latency import BSC
from wmrlab.perf.live_jobs import client_at, job_id, wait_status
from wmrlab.perf.service import _Server

QUEUE_CAP = 5


def _short_job(client: httpx.Client) -> float:
    start = time.perf_counter()
    job = job_id(client.post("/api/jobs", json={"kind": "simulate", "scenario": {
        "controller": BSC, "duration": 0.01, "initial_pose": [round(time.time() % 1, 6), 0, 0]}}))
    if wait_status(client, job) != "succeeded":
        raise RuntimeError(f"the short job {job} did not succeed")
    return time.perf_counter() - start


LONG_JOBS = {  # (route, body) of a job of a minute or more on a loaded machine
    "tunings": ("/api/jobs", {"kind": "tune", "spec": {"controller": BSC, "population": 30, "generations": 2000,
                                                       "scenario": {"duration": 3.0}}}),
    "campaigns": ("/api/campaigns", {"spec": {"base": {"duration": 10.0}, "samples": 20000,
                                              "vary": {"initial_pose": {"y": {"uniform": [-0.5, 0.5]}}}}}),
}
# a small job of the kind in each pool process first: its loops loaded (or compiled, on a machine's first run),
# which nothing interrupts, are not what is measured
SMALL = {"tunings": {"population": 4, "generations": 1}, "campaigns": {"samples": 2}}


def victim_behind(server: _Server, what: str = "tunings") -> tuple[float, float]:
    """(the victim's short job behind two long tunings or campaigns of another client, the same on the idle
    server)."""
    route, body = LONG_JOBS[what]
    with client_at(server, "127.0.0.1") as hog, client_at(server, "127.0.0.2") as victim:
        for _ in range(2):  # each pool process loads the loops at its first job
            _short_job(victim)
        idle = min(_short_job(victim) for _ in range(3))
        small = [job_id(hog.post(route, json={**body, "spec": {**body["spec"], **SMALL[what], "seed": s}}))
                 for s in (1, 2)]
        for job in small:
            wait_status(hog, job)
        long = [job_id(hog.post(route, json={**body, "spec": {**body["spec"], "seed": s}})) for s in (1, 2)]
        for job in long:
            wait_status(hog, job, ("running",))
        time.sleep(1.0)
        behind = _short_job(victim)
        for job in long:
            hog.post(f"/api/jobs/{job}/cancel")
        for job in long:
            wait_status(hog, job)
    return behind, idle


def forged_floods(server: _Server) -> tuple[int, int]:
    """(submissions accepted of 30 concurrent ones of one client, of 200 forged ones of another), cap 5 each."""
    with client_at(server, "127.0.0.2") as honest, ThreadPoolExecutor(30) as pool:
        answers = list(pool.map(lambda i: honest.post("/api/jobs", json=_queued(i)), range(30)))
    concurrent = sum(a.status_code == 202 for a in answers)
    with client_at(server, "127.0.0.1") as forger:
        forged = sum(forger.post("/api/jobs", json=_queued(i), headers={"X-Forwarded-For": f"10.{i}.0.1"})
                     .status_code == 202 for i in range(200))
    return concurrent, forged


def _queued(i: int) -> dict:
    return {"kind": "simulate", "scenario": {"controller": BSC, "duration": 0.1, "initial_pose": [i, 0, 0]}}


def figures() -> list[dict]:
    with tempfile.TemporaryDirectory(prefix="wmrlab-bench-fair-share-") as directory:
        server = _Server(f"sqlite:///{Path(directory) / 'bench.sqlite'}", Path(directory), workers=2)
        try:
            behind, idle = victim_behind(server, "tunings")
            behind_campaigns, idle_campaigns = victim_behind(server, "campaigns")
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
        {"name": "victim's 0.01-s job behind another client's two long campaigns",
         "value": round(behind_campaigns, 3), "unit": "s", "baseline": round(idle_campaigns, 3),
         "ratio": round(behind_campaigns / idle_campaigns, 1),
         "note": "target ≤ 2 s; 2 workers, both held by 20,000-sample campaigns (3 controllers, 10 s each) of one "
                 "client, which yield between chunks; baseline as above"},
        *cancel_latency.figures(),
        {"name": f"30 concurrent submissions of one client at a queue cap of {QUEUE_CAP}: accepted",
         "value": concurrent, "unit": "jobs", "note": f"target: {QUEUE_CAP}"},
        {"name": f"200 submissions with forged X-Forwarded-For clients, cap {QUEUE_CAP}: accepted", "value": forged,
         "unit": "jobs", "note": f"target: {QUEUE_CAP}; no --trusted-proxy: every one is the peer's own client, "
                                 "refused past its cap"},
    ]
