"""The first visit: on an empty database, one line about wmrlab and one button that runs the thesis's comparison
and lands on its results; once runs are stored, / opens the runs."""

from __future__ import annotations

import re

import pytest

from tests.e2e.conftest import running_server


@pytest.fixture(scope="module")
def empty_server(tmp_path_factory):
    with running_server(tmp_path_factory.mktemp("wmrlab-empty")) as running:
        yield running


def test_the_first_screen_runs_the_thesis_comparison_in_one_click(page, empty_server, screenshot):
    home = empty_server.http.get("/api/home").json()
    assert home["runs"] == 0
    page.goto(empty_server.url("/"))
    description = page.locator("[data-home=description]")
    description.wait_for()
    assert description.inner_text() == home["description"]
    buttons = page.locator("main button")
    assert buttons.count() == 1
    screenshot(page, "first-visit-empty")

    buttons.click()
    page.wait_for_url(re.compile(r".*/compare\?runs=[\d,]+$"), timeout=180_000)
    page.wait_for_selector("[data-ready=true]", timeout=120_000)
    ids = [int(i) for i in page.url.split("runs=")[1].split(",")]
    runs = [empty_server.http.get(f"/api/runs/{i}").json() for i in ids]
    offered = {(c["reference"], controller) for c in home["comparison"] for controller in c["controllers"]}
    assert {(r["trajectory"], r["controller"]) for r in runs} == offered and len(runs) == 6
    labels = {c["name"]: c["label"] for c in empty_server.http.get("/api/controllers").json()}
    for run in runs:  # each run named for its own controller
        assert run["name"] == f"{labels[run['controller']]}, {run['trajectory']}, [0, 0, 0]"
    assert page.locator(".chip").count() == 6
    screenshot(page, "first-visit-comparison")

    page.goto(empty_server.url("/"))
    page.wait_for_url(re.compile(r".*/runs$"))
    page.wait_for_selector("main h1")
    assert page.inner_text("main h1").startswith("Runs")
