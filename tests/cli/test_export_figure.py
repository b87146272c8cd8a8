"""`wmrlab export figure` and `GET /api/export/figure` give the same figure from the same stored runs."""

from __future__ import annotations

import io
import json
import re
import shutil
import xml.etree.ElementTree as ET
import zipfile

import pytest
from fastapi.testclient import TestClient
from typer.testing import CliRunner

from tests.api.conftest import api_settings
from tests.reports.stored import populate
from wmrlab.api import create_app
from wmrlab.cli.main import app

needs_chromium = pytest.mark.skipif(not shutil.which("chromium"), reason="apt-get install chromium")


@pytest.fixture(scope="module")
def stored(tmp_path_factory):
    return populate(tmp_path_factory.mktemp("figure") / "wmrlab.sqlite")


@pytest.fixture(scope="module")
def service(stored):
    with TestClient(create_app(api_settings(stored.url), dispatch=False)) as client:
        yield client


def cli(*args: str) -> bytes:
    result = CliRunner().invoke(app, ["export", "figure", *args])
    assert result.exit_code == 0, (result.output, result.exception)
    return result.stdout_bytes


def test_the_command_and_the_route_give_the_same_figure_with_the_window(stored, service):
    runs = ",".join(map(str, stored.eight_runs))
    local = cli("--db", stored.url, "--runs", runs, "--kind", "errors", "--format", "json", "--width", "single",
                "--from", "1")
    remote = service.get("/api/export/figure", params={"runs": runs, "kind": "errors", "format": "json",
                                                       "width": "single", "t0": 1})
    assert remote.status_code == 200 and remote.headers["content-type"] == "application/json"
    assert local == remote.content
    figure = json.loads(local)
    assert figure["layout"]["width"] == 336 and figure["layout"]["xaxis"]["range"][0] == 1
    # The dashboard draws the same traces (at its own size and font).
    page = service.get("/api/figures", params={"runs": runs, "kinds": "errors", "t0": 1}).json()["figures"]["errors"]
    assert page["data"] == figure["data"]


def test_bad_requests_name_the_field(stored, service):
    runs = ",".join(map(str, stored.eight_runs))
    for params, field in (({"kind": "bode"}, "kind"), ({"width": "triple"}, "width"), ({"t0": 3, "t1": 1}, "t1"),
                          ({"format": "gif"}, "format")):
        response = service.get("/api/export/figure", params={"runs": runs, **params})
        assert response.status_code == 422, response.text
        assert response.json()["detail"][0]["field"] == field
    assert service.get("/api/export/figure", params={"runs": "999999"}).status_code == 404
    assert service.get("/api/export/figure", params={"tuning": stored.tuning_id, "kind": "path"}).status_code == 422
    result = CliRunner().invoke(app, ["export", "figure", "--db", stored.url, "--kind", "path"])
    assert result.exit_code != 0 and "--runs" in str(result.exception)


@needs_chromium
def test_svg_from_the_command_and_from_the_route_look_the_same(stored, service, tmp_path):
    runs = ",".join(map(str, stored.linear_runs))
    out = tmp_path / "path.svg"
    cli("--db", stored.url, "--runs", runs, "--kind", "path", "-o", str(out), "--width", "single")
    remote = service.get("/api/export/figure", params={"runs": runs, "kind": "path", "width": "single"})
    assert remote.headers["content-type"].startswith("image/svg+xml")
    assert 'filename="wmrlab-path-runs-' in remote.headers["content-disposition"]
    root = ET.fromstring(out.read_bytes())
    assert (root.get("width"), root.get("height")) == ("336", "302")

    def unique_ids_removed(svg: bytes) -> str:  # Plotly names its clip paths with random ids
        text = svg.decode()
        return re.sub(r"(defs-|clip|topdefs-|legend|trace)[0-9a-f]{6}", r"\1ID", text)

    assert unique_ids_removed(out.read_bytes()) == unique_ids_removed(remote.content)


@needs_chromium
def test_all_figures_of_a_view_come_as_one_zip(stored, service):
    response = service.get("/api/export/figure", params={"runs": ",".join(map(str, stored.eight_runs)),
                                                         "kind": "all", "format": "pdf"})
    assert response.status_code == 200 and response.headers["content-type"] == "application/zip"
    names = zipfile.ZipFile(io.BytesIO(response.content)).namelist()
    assert [n.split("-")[1] for n in names] == ["path", "errors", "velocities", "torques"]
    for name in names:
        assert zipfile.ZipFile(io.BytesIO(response.content)).read(name).startswith(b"%PDF-")


def test_a_grouped_figure_is_the_same_from_the_command_the_route_and_the_page(stored, service):
    runs = ",".join(map(str, stored.linear_runs + stored.eight_runs))
    local = cli("--db", stored.url, "--runs", runs, "--kind", "errors", "--format", "json", "--group", "controller")
    remote = service.get("/api/export/figure", params={"runs": runs, "kind": "errors", "format": "json",
                                                       "group": "controller"})
    assert local == remote.content
    page = service.get("/api/figures", params={"runs": runs, "kinds": "errors", "group": "controller"}).json()
    assert page["figures"]["errors"]["data"] == json.loads(local)["data"]
    assert any(t["meta"]["role"] == "band" for t in json.loads(local)["data"])
    refused = CliRunner().invoke(app, ["export", "figure", "--db", stored.url, "--runs", runs, "--kind", "errors",
                                       "--group", "colour"])
    assert refused.exit_code != 0 and "controller, scenario" in str(refused.exception or refused.output)
