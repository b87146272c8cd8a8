"""The routes behind the first screen, the thesis page's downloads and the compare view's group bands."""

from __future__ import annotations

import csv
import io

import pytest
from fastapi.testclient import TestClient

from tests.reports.stored import populate
from wmrlab.api import create_app
from wmrlab.db import Database
from wmrlab.db.migrate import upgrade
from wmrlab.reports import render
from wmrlab.reports.figures.catalog import run_figures
from wmrlab.db.selection import stored_runs
from wmrlab.records.selection import RunSelection
from wmrlab.settings import Settings
from wmrlab.scenario import ScenarioSpec
from wmrlab.thesis import reproduce, reproduction_tables


@pytest.fixture(scope="module")
def stored(tmp_path_factory):
    return populate(tmp_path_factory.mktemp("pages") / "wmrlab.sqlite")


@pytest.fixture(scope="module")
def api(stored):
    with TestClient(create_app(Settings(database_url=stored.url, workers=0, allowed_hosts="testserver"))) as client:
        yield client


def test_home_counts_what_is_stored_and_offers_the_thesis_comparison(api, stored):
    body = api.get("/api/home").json()
    assert body["runs"] == len(stored.linear_runs) + len(stored.eight_runs) + len(stored.tuned_runs)
    assert body["jobs"] == 3
    assert [c["reference"] for c in body["comparison"]] == ["linear", "eight"]
    for entry in body["comparison"]:
        assert entry["scenario"]["trajectory"]["type"] == entry["reference"]
        assert len(entry["controllers"]) == 3
        for controller in entry["controllers"]:  # every entry runs as it is offered
            ScenarioSpec.parse({**entry["scenario"], "controller": controller})


def test_home_on_an_empty_database_counts_nothing(tmp_path):
    db = Database(f"sqlite:///{tmp_path / 'empty.sqlite'}")
    upgrade(db)
    db.dispose()
    with TestClient(create_app(Settings(database_url=db.url, workers=0, allowed_hosts="testserver"))) as client:
        body = client.get("/api/home").json()
    assert (body["runs"], body["jobs"]) == (0, 0) and "wmrlab" in body["description"]


@pytest.mark.parametrize("fmt", ["csv", "latex", "markdown"])
def test_the_thesis_tables_download_as_the_cli_renders_them(api, fmt):
    response = api.get("/api/thesis/export", params={"format": fmt})
    assert response.status_code == 200
    assert response.headers["content-disposition"].startswith('attachment; filename="wmrlab-thesis-tables.')
    assert response.text == render(reproduction_tables(reproduce()), fmt)


def test_the_thesis_csv_carries_every_reproduced_row(api):
    rows = list(csv.reader(io.StringIO(api.get("/api/thesis/export", params={"format": "csv"}).text)))
    assert len([r for r in rows if r]) > len(reproduce().rows)  # a header per table at least


def test_a_thesis_download_in_an_unknown_format_names_the_field(api):
    response = api.get("/api/thesis/export", params={"format": "docx"})
    assert response.status_code == 422
    assert "format" in response.text


def test_figures_grouped_are_the_figure_definitions_grouped(api, stored):
    ids = stored.linear_runs + stored.eight_runs
    served = api.get("/api/figures", params={"runs": ",".join(map(str, ids)), "kinds": "errors",
                                             "group": "controller"}).json()["figures"]["errors"]
    db = Database(stored.url)
    built = run_figures(stored_runs(db, RunSelection(runs=tuple(ids))), ["errors"], group="controller")["errors"]
    db.dispose()
    assert [(t["name"], t["meta"]) for t in served["data"]] == [(t["name"], t["meta"]) for t in built["data"]]
    assert any(t["meta"]["role"] == "band" for t in served["data"])
    refused = api.get("/api/figures", params={"runs": ",".join(map(str, ids)), "group": "colour"})
    assert refused.status_code == 422 and "group" in refused.text
