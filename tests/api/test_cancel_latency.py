"""Cancel takes effect within seconds for every job kind against a real `wmrlab serve`, while the job computes a
batch, cell or chunk far longer than that, and also while its pool process still loads its loops (a process
that polls nothing then: the dispatcher ends the job after its grace and stops the process). Nothing is stored
for the cancelled job, and the slot takes the next job."""

from __future__ import annotations

import time

import httpx
import pytest

from tests.api.live import wait_all
from tests.api.test_fair_share import serve
from tests.databases import fresh_database
from wmrlab.perf.cancel_latency import CANCELLED_JOBS

CANCEL_BOUND = 4.0  # seconds: the target is 2 (`wmrlab bench --only reliability` measures it); slack for a loaded CI


def _server(directory, env: dict[str, str] | None = None):
    with fresh_database("sqlite", directory, migrated=False) as url:
        live = serve(url, directory / "server.log", workers=1, env=env)
        try:
            yield live
        finally:
            live.stop()


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    """One pool process: each forced cancel replaces it, so the next kind's job starts in a fresh process."""
    yield from _server(tmp_path_factory.mktemp("cancel-latency"))


@pytest.fixture(scope="module")
def cold_server(tmp_path_factory):
    """Empty kernel caches: a job's first loop compiles for seconds, and is never done (each cancel kills it)."""
    directory = tmp_path_factory.mktemp("cancel-compiling")
    yield from _server(directory, {"WMRLAB_KERNEL_DIR": str(directory / "kernels"),
                                   "NUMBA_CACHE_DIR": str(directory / "numba")})


def _submitted(answer: httpx.Response) -> tuple[int, dict]:
    """(the job's id, the answer's body)."""
    assert answer.status_code == 202, answer.text
    body = answer.json()
    return (body["job"]["id"] if "job" in body else body["id"]), body


def _status_after(client: httpx.Client, job_id: int, leaving: str, timeout: float) -> str:
    deadline = time.monotonic() + timeout
    while (status := client.get(f"/api/jobs/{job_id}").json()["status"]) == leaving:
        assert time.monotonic() < deadline, f"job {job_id} still {status} after {timeout} s"
        time.sleep(0.02)
    return status


def _cancel_within_bound(client: httpx.Client, job: int, what: str, server) -> None:
    """Cancel the running `job` and check that it reads cancelled within CANCEL_BOUND (printing how long)."""
    started = time.monotonic()
    assert client.post(f"/api/jobs/{job}/cancel").status_code == 202
    status = _status_after(client, job, "running", timeout=60)
    took = time.monotonic() - started
    print(f"{what}: cancelled {took:.2f} s after the request")
    assert status == "cancelled"
    assert took < CANCEL_BOUND, f"the {what} job took {took:.1f} s to cancel:\n{server.log()[-3000:]}"


@pytest.mark.parametrize("kind", list(CANCELLED_JOBS))
def test_a_computing_job_of_each_kind_is_cancelled_within_seconds(server, kind):
    route, body = CANCELLED_JOBS[kind]
    with httpx.Client(base_url=server.url, timeout=60) as client:
        job, submitted = _submitted(client.post(route, json=body))
        assert _status_after(client, job, "queued", timeout=60) == "running"
        time.sleep(1.0)  # inside its first batch, cell or chunk (or still loading its loops)
        _cancel_within_bound(client, job, kind, server)
        assert client.get("/api/runs").json()["total"] == 0  # no run of any cancelled job
        if kind in ("benchmark", "campaign"):  # its record reads cancelled: no cell finished, no summary
            record = client.get(f"/api/{kind}s/{submitted[kind + '_id']}").json()
            assert record["status"] == "cancelled", record
            assert record["done"] == 0 if kind == "benchmark" else record["summary"] is None, record
        after, _ = _submitted(client.post("/api/jobs", json={"kind": "simulate", "scenario": {
            "controller": "bsc", "duration": 0.05, "initial_pose": [len(kind), 0, 0]}}))
        (done,) = wait_all(client, [after])
        assert done["status"] == "succeeded"
    with httpx.Client(base_url=server.url, timeout=60) as client:  # the short job's run is the only one stored
        client.delete(f"/api/runs/{done['run_ids'][0]}")


@pytest.mark.parametrize("kind", list(CANCELLED_JOBS))
def test_a_job_still_compiling_its_loops_is_cancelled_within_seconds(cold_server, kind):
    route, body = CANCELLED_JOBS[kind]
    with httpx.Client(base_url=cold_server.url, timeout=60) as client:
        job, _ = _submitted(client.post(route, json=body))
        deadline = time.monotonic() + 120
        while client.get(f"/api/jobs/{job}").json()["compiling"] is None:  # polls nothing while it compiles
            assert time.monotonic() < deadline, f"the {kind} job never said that it compiles"
            time.sleep(0.02)
        _cancel_within_bound(client, job, f"{kind}, compiling", cold_server)
        assert client.get("/api/runs").json()["total"] == 0
    if kind != "simulate":  # a cooperative job that polls nothing meanwhile: the dispatcher ended it
        assert f"job {job}: not stopped" in cold_server.log()
