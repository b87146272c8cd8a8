"""Submitting and following jobs on a `wmrlab serve` for the bench figures: a client per loopback address,
the job id of any submission's answer, waiting for a state."""

from __future__ import annotations

import time

import httpx

from wmrlab.perf.service import _Server

FINISHED = ("succeeded", "failed", "cancelled")


def client_at(server: _Server, address: str) -> httpx.Client:
    """A client from `address` (127.0.0.x): without tokens, a client is its address."""
    return httpx.Client(base_url=server.url, timeout=60, transport=httpx.HTTPTransport(local_address=address))


def status(client: httpx.Client, job_id: int) -> str:
    return client.get(f"/api/jobs/{job_id}").json()["status"]


def wait_status(client: httpx.Client, job_id: int, states=FINISHED, timeout: float = 600) -> str:
    """The job's status once it is one of `states`."""
    deadline = time.monotonic() + timeout
    while (now := status(client, job_id)) not in states:
        if time.monotonic() > deadline:
            raise RuntimeError(f"job {job_id} still {now} after {timeout} s")
        time.sleep(0.01)
    return now


def job_id(answer: httpx.Response) -> int:
    """The job of a submission's answer (a job, or a campaign or benchmark with its job)."""
    answer.raise_for_status()
    body = answer.json()
    return body["job"]["id"] if "job" in body else body["id"]
