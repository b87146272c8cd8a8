"""The first visit: on an empty database, one line about wmrlab and one button that runs the thesis's comparison
and lands on its results; once runs are stored, / opens the runs."""

from __future__ import annotations

import re
from urllib.parse import parse_qs, urlparse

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
    # one comparison per reference: the first opened, the other linked from it (?also=)
    page.wait_for_url(re.compile(r".*/compare\?runs=[\d,]+&also=[\d,]+$"), timeout=180_000)
    page.wait_for_selector("[data-ready=true]", timeout=120_000)
    query = parse_qs(urlparse(page.url).query)
    shown = [int(i) for i in query["runs"][0].split(",")]
    other = [int(i) for i in query["also"][0].split(",")]
    runs = [empty_server.run(i) for i in shown + other]
    offered = {(c["reference"], controller) for c in home["comparison"] for controller in c["controllers"]}
    assert {(r["trajectory"], r["controller"]) for r in runs} == offered and len(runs) == 6
    assert len({r["trajectory"] for r in runs[:len(shown)]}) == 1  # one reference per comparison
    labels = {c["name"]: c["label"] for c in empty_server.http.get("/api/controllers").json()}
    for run in runs:  # each run named for its own controller
        assert run["name"] == f"{labels[run['controller']]}, {run['trajectory']}, [0, 0, 0]"
    assert page.locator(".chip").count() == len(shown) == 3
    # the legend says only what tells the runs apart: their controller
    legend = page.evaluate("() => document.querySelector('[data-figure=errors]').data.filter(t => t.meta"
                           " && t.meta.role === 'run' && t.showlegend !== false).map(t => t.name)")
    assert sorted(legend) == sorted(labels[r["controller"]] for r in runs[:len(shown)])
    screenshot(page, "first-visit-comparison")
    page.click("[data-part=sibling-comparisons] a")
    page.wait_for_url(re.compile(rf".*/compare\?runs={query['also'][0]}&also={query['runs'][0]}$"))
    page.wait_for_selector("[data-ready=true]", timeout=120_000)
    assert page.locator(".chip").count() == len(other)

    page.goto(empty_server.url("/"))
    page.wait_for_url(re.compile(r".*/runs$"))
    page.wait_for_selector("main h1")
    assert page.inner_text("main h1").startswith("Runs")
