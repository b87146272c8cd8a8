"""Fair use against a real `wmrlab serve`: the queue cap holds under concurrent submissions (SQLite and
PostgreSQL), and X-Forwarded-For names a client only when it comes from a trusted proxy."""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor

import httpx
import pytest

from tests.api.live import LiveProcess, LiveServer, free_port
from tests.databases import backend_params, fresh_database


def serve(db_url: str, log, *args: str, workers: int = 0, env: dict[str, str] | None = None) -> LiveServer:
    """`wmrlab serve --workers N --auth off ARGS…` (by default no worker: jobs stay queued); without auth the
    client is the peer's address."""
    server = LiveServer.__new__(LiveServer)
    server.port = free_port()
    server.url = f"http://127.0.0.1:{server.port}"
    LiveProcess.__init__(server, ["serve", "--port", str(server.port), "--workers", str(workers), "--auth", "off",
                                  *args], db_url, log, env)
    server.wait_ready()
    return server


def simulation(i: int) -> dict:
    return {"kind": "simulate", "scenario": {"controller": "bsc", "duration": 0.1, "initial_pose": [i, 0, 0]}}


@pytest.fixture(params=backend_params())
def db_url(request, tmp_path) -> str:
    with fresh_database(request.param, tmp_path, migrated=False) as url:
        yield url


def test_thirty_concurrent_submissions_at_a_cap_of_five_queue_five(db_url, tmp_path):
    server = serve(db_url, tmp_path / "server.log", env={"WMRLAB_MAX_QUEUED_PER_CLIENT": "5"})
    try:
        with httpx.Client(base_url=server.url, timeout=60,
                          limits=httpx.Limits(max_connections=30)) as client, ThreadPoolExecutor(30) as pool:
            answers = list(pool.map(lambda i: client.post("/api/jobs", json=simulation(i)), range(30)))
            statuses = sorted(a.status_code for a in answers)
            assert statuses == [202] * 5 + [429] * 25
            refused = next(a for a in answers if a.status_code == 429)
            (error,) = refused.json()["detail"]
            assert error["field"] == "client" and "WMRLAB_MAX_QUEUED_PER_CLIENT" in error["message"]
            assert refused.headers["retry-after"] == "10"
            assert client.get("/api/jobs", params={"status": "queued"}).json()["total"] == 5
    finally:
        server.stop()


def forged_flood(server: LiveServer, count: int) -> list[httpx.Response]:
    with httpx.Client(base_url=server.url, timeout=60) as client:
        return [client.post("/api/jobs", json=simulation(i), headers={"X-Forwarded-For": f"10.0.{i}.7"})
                for i in range(count)]


def test_forged_forwarded_for_headers_do_not_make_new_clients(tmp_path):
    with fresh_database("sqlite", tmp_path, migrated=False) as url:
        server = serve(url, tmp_path / "server.log", env={"WMRLAB_SUBMISSIONS_PER_MINUTE": "5"})
        try:
            answers = forged_flood(server, 20)
        finally:
            server.stop()
    assert [a.status_code for a in answers] == [202] * 5 + [429] * 15
    assert {a.json()["detail"][0]["value"] for a in answers[5:]} == {"address:127.0.0.1"}


def test_a_trusted_proxy_names_its_clients(tmp_path):
    with fresh_database("sqlite", tmp_path, migrated=False) as url:
        server = serve(url, tmp_path / "server.log", "--trusted-proxy", "127.0.0.1",
                       env={"WMRLAB_SUBMISSIONS_PER_MINUTE": "5"})
        try:
            answers = forged_flood(server, 8)
        finally:
            server.stop()
    assert [a.status_code for a in answers] == [202] * 8  # eight clients behind the proxy, one submission each
