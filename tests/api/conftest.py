from __future__ import annotations

import time

import pytest
from fastapi.testclient import TestClient

from wmrlab.api import create_app
from wmrlab.settings import Settings

FINISHED = {"succeeded", "failed", "cancelled"}


def api_settings(path, **overrides) -> Settings:
    values = dict(database_url=f"sqlite:///{path}", workers=1, lease_seconds=5, heartbeat_seconds=0.2,
                  poll_seconds=0.1, max_body_bytes=65536)
    return Settings(**{**values, **overrides})


@pytest.fixture(scope="module")
def client(tmp_path_factory):
    """A service with one pool process, shared by a module's tests."""
    with TestClient(create_app(api_settings(tmp_path_factory.mktemp("api") / "wmrlab.sqlite"))) as c:
        yield c


@pytest.fixture
def queue_only(tmp_path):
    """A service that queues jobs but runs none (as when only `wmrlab worker` processes execute them)."""
    with TestClient(create_app(api_settings(tmp_path / "q.sqlite"), dispatch=False)) as c:
        yield c


def wait_job(client, job_id: int, timeout: float = 60.0, until=lambda job: job["status"] in FINISHED) -> dict:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        job = client.get(f"/api/jobs/{job_id}").json()
        if until(job):
            return job
        time.sleep(0.02)
    raise AssertionError(f"job {job_id} not done after {timeout} s: {job}")


def run_job(client, body: dict, **kwargs) -> dict:
    response = client.post("/api/jobs", json=body, **kwargs)
    assert response.status_code == 202, response.text
    return wait_job(client, response.json()["id"])
