"""GET /api/export/controller: a stored run's controller as the C export (a .zip), a ROS 2 parameter file or
JSON, the same files as `wmrlab export controller --run`; 404 for a run not stored, 422 for a bad option."""

from __future__ import annotations

import io
import zipfile

import pytest
import yaml
from fastapi.testclient import TestClient

from tests.api.conftest import api_settings
from tests.runtime.test_lab_controller import stored  # noqa: F401 - the stored sampled run fixture
from wmrlab.api import create_app
from wmrlab.db import Database
from wmrlab.deploy import stored_runtime
from wmrlab.deploy.c_export import export_c


@pytest.fixture(scope="module")
def api(stored):  # noqa: F811
    with TestClient(create_app(api_settings(stored[0], workers=0))) as client:
        yield client


def test_the_c_export_of_a_run_is_a_zip_of_the_two_files(api, stored):  # noqa: F811
    url, run_id, _ = stored
    answer = api.get("/api/export/controller", params={"run": run_id, "format": "c", "output": "wheel_speed"})
    assert answer.status_code == 200 and answer.headers["content-type"] == "application/zip"
    assert f'filename="wmr_controller-run-{run_id}.zip"' in answer.headers["content-disposition"]
    files = zipfile.ZipFile(io.BytesIO(answer.content))
    expected = export_c(stored_runtime(Database(url), run=run_id, output="wheel_speed")).files()
    assert {name: files.read(name).decode() for name in files.namelist()} == expected


def test_ros2_parameters_and_json_of_a_run(api, stored):  # noqa: F811
    _, run_id, spec = stored
    yaml_answer = api.get("/api/export/controller", params={"run": run_id, "format": "ros2-params", "node": "burger"})
    assert yaml_answer.status_code == 200 and yaml_answer.headers["content-type"].startswith("application/yaml")
    assert yaml.safe_load(yaml_answer.text)["burger"]["ros__parameters"]["gains"] == spec.full_gains()
    json_answer = api.get("/api/export/controller", params={"run": run_id, "format": "json"})
    assert json_answer.json()["gains"] == spec.full_gains() and json_answer.json()["rate"] == 250.0


def test_what_is_not_there_or_not_allowed(api, stored):  # noqa: F811
    _, run_id, _ = stored
    assert api.get("/api/export/controller", params={"run": 999_999}).status_code == 404
    assert api.get("/api/export/controller", params={"run": run_id, "format": "rust"}).status_code == 422
    assert api.get("/api/export/controller", params={"run": run_id, "node": "1bad"}).status_code == 422
    assert api.get("/api/export/controller").status_code == 422  # neither run nor tuning
