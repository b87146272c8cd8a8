from __future__ import annotations

import time

import pytest
from fastapi.testclient import TestClient

from tests.databases import backend_params, fresh_database
from wmrlab.api import create_app
from wmrlab.settings import Settings

FINISHED = {"succeeded", "failed", "cancelled"}
TEST_CLIENT_HOST = "testserver"  # the Host header of Starlette's TestClient


def api_settings(database, **overrides) -> Settings:
    """Settings of a test service on `database`: a database URL, or the path of a SQLite file. Authentication
    is off unless `auth="required"` is given (tests of tokens and sessions ask for it)."""
    url = database if isinstance(database, str) and "://" in database else f"sqlite:///{database}"
    values = dict(database_url=url, workers=1, lease_seconds=5, heartbeat_seconds=0.2,
                  poll_seconds=0.1, max_body_bytes=65536, allowed_hosts=TEST_CLIENT_HOST, auth="off")
    return Settings(**{**values, **overrides})


@pytest.fixture(scope="module", params=backend_params())
def api_backend(request) -> str:
    return request.param


@pytest.fixture(scope="module")
def client(api_backend, tmp_path_factory):
    """A service with one pool process, shared by a module's tests, on each backend."""
    with fresh_database(api_backend, tmp_path_factory.mktemp("api")) as url:
        with TestClient(create_app(api_settings(url))) as c:
            yield c


@pytest.fixture
def queue_only(api_backend, tmp_path):
    """A service that queues jobs but runs none (as when only `wmrlab worker` processes execute them)."""
    with fresh_database(api_backend, tmp_path, migrated=False) as url:
        with TestClient(create_app(api_settings(url), dispatch=False)) as c:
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
