"""schemathesis over the OpenAPI schema: whatever it sends, the service never answers with a 5xx."""

from __future__ import annotations

import tempfile
from pathlib import Path

import pytest
import schemathesis
from fastapi.testclient import TestClient
from hypothesis import HealthCheck, settings
from schemathesis.checks import not_a_server_error

from tests.api.conftest import api_settings
from wmrlab.api import create_app

_DIRECTORY = tempfile.TemporaryDirectory(prefix="wmrlab-fuzz-")
# API only (no dispatcher): queued jobs stay queued, so the fuzzing exercises validation and storage, and no
# generated scenario occupies the machine.
app = create_app(api_settings(Path(_DIRECTORY.name) / "fuzz.sqlite"), dispatch=False)
schema = schemathesis.openapi.from_asgi("/openapi.json", app).exclude(
    path="/api/jobs/{job_id}/events")  # a stream that stays open while its job is queued


@pytest.fixture(scope="module", autouse=True)
def running_app():
    with TestClient(app) as client:  # runs the lifespan: database, services
        client.post("/api/jobs", json={"kind": "simulate", "scenario": {"controller": "bsc", "duration": 0.1}})
        yield
    _DIRECTORY.cleanup()


@schema.parametrize()
@settings(max_examples=50, deadline=None, suppress_health_check=list(HealthCheck))
def test_no_server_errors(case):
    response = case.call()
    case.validate_response(response, checks=[not_a_server_error])
