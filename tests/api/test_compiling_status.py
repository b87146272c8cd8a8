"""A job waiting for a loop to compile says so: GET /api/jobs/{id}, the jobs list and the event stream."""

from __future__ import annotations

import json

import pytest
from fastapi.testclient import TestClient

from tests.api.conftest import api_settings
from tests.databases import fresh_database
from wmrlab.api import create_app
from wmrlab.db import Database
from wmrlab.db.repositories import JobStore
from wmrlab.jobs.context import TaskContext

SCENARIO = {"controller": "bsc_npid", "duration": 1.0}


@pytest.fixture
def service(tmp_path):
    """A service that queues jobs (none runs them) and the task context of the one it just queued, claimed."""
    with fresh_database("sqlite", tmp_path, migrated=False) as url:
        with TestClient(create_app(api_settings(url), dispatch=False)) as client:
            job_id = client.post("/api/jobs", json={"kind": "simulate", "scenario": SCENARIO}).json()["id"]
            db = Database(url)
            (claimed,) = JobStore(db).claim("a-worker", 1, lease_seconds=60)
            assert claimed.job.id == job_id
            yield client, TaskContext(db, claimed.lease)


def compiling(client: TestClient, job_id: int) -> dict | None:
    one = client.get(f"/api/jobs/{job_id}").json()["compiling"]
    listed = [j for j in client.get("/api/jobs").json()["items"] if j["id"] == job_id][0]["compiling"]
    if one is None or listed is None:
        assert listed == one
        return one
    # the jobs table says what the job page says; the elapsed time as of its own, later, request
    assert {**listed, "elapsed_seconds": None} == {**one, "elapsed_seconds": None}
    assert listed["elapsed_seconds"] >= one["elapsed_seconds"]
    return one


def test_a_job_is_compiling_from_its_compiling_event_until_its_compiled_one(service):
    client, ctx = service
    assert compiling(client, ctx.job_id) is None
    ctx.note("compiling", {"loop": "the BSC+NPID loop",
                           "message": "compiling the BSC+NPID loop, first run on this machine"})
    note = compiling(client, ctx.job_id)
    assert note["loop"] == "the BSC+NPID loop" and note["elapsed_seconds"] >= 0
    assert note["message"] == "compiling the BSC+NPID loop, first run on this machine"
    ctx.report(0.0)  # progress alone does not end it
    assert compiling(client, ctx.job_id)["since"] == note["since"]
    ctx.note("compiled", {"loop": "the BSC+NPID loop", "seconds": 4.2})
    assert compiling(client, ctx.job_id) is None
    with client.stream("GET", f"/api/jobs/{ctx.job_id}/events") as stream:  # the stream carries both events
        ctx.cancelled()
        events = [line.partition(":")[2].strip() for line in stream.iter_lines() if line.startswith("event:")]
    assert events[events.index("compiling") + 1] == "compiled" and events[-1] == "end"


def test_a_job_requeued_while_compiling_is_no_longer_compiling(service):
    client, ctx = service
    ctx.note("compiling", {"loop": "the BSC+NPID loop", "message": "compiling the BSC+NPID loop"})
    assert compiling(client, ctx.job_id) is not None
    assert JobStore(ctx.db).release(ctx.lease)  # its worker stopped mid-compile
    job = client.get(f"/api/jobs/{ctx.job_id}").json()
    assert job["status"] == "queued" and job["compiling"] is None
    (again,) = JobStore(ctx.db).claim("another-worker", 1, lease_seconds=60)
    assert compiling(client, again.job.id) is None  # its next attempt has compiled nothing yet


def test_the_compiling_data_goes_out_on_the_stream_as_recorded(service):
    client, ctx = service
    ctx.note("compiling", {"loop": "the BSC+NPID loop", "message": "compiling the BSC+NPID loop"})
    ctx.cancelled()
    with client.stream("GET", f"/api/jobs/{ctx.job_id}/events") as stream:
        lines = list(stream.iter_lines())
    data = [json.loads(lines[i + 1].partition(":")[2]) for i, line in enumerate(lines) if line == "event: compiling"]
    assert data == [{"job_id": ctx.job_id, "loop": "the BSC+NPID loop", "message": "compiling the BSC+NPID loop"}]
