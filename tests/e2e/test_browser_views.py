"""Every view opens directly from its URL (bookmarks and shared links work)."""

from __future__ import annotations

import tomllib
from pathlib import Path

import pytest

from tests.e2e.scenarios import CONTROLLERS, SHORT_LINEAR

TABLES = Path(__file__).resolve().parents[2] / "experiments" / "thesis" / "tables.toml"


@pytest.fixture(scope="module")
def stored(server):
    runs = server.simulate({**SHORT_LINEAR, "name": "views fixture"}, CONTROLLERS)
    job = server.tune({"controller": "bsc", "population": 6, "generations": 3, "seed": 3,
                       "scenario": {"duration": 1.0, "trajectory": {"type": "linear"}}})
    return {"runs": runs, "tune_job": job["id"], "tuning": job["tuning_id"]}


def views(stored):
    runs = ",".join(map(str, stored["runs"]))
    return [
        ("/", "Runs"),
        ("/runs", "Runs"),
        ("/runs?controller=bsc_npid&sort=rms_epose&order=asc", "Runs"),
        ("/new", "New experiment"),
        (f"/compare?runs={runs}", "Compare runs"),
        (f"/jobs/{stored['tune_job']}", f"Job {stored['tune_job']}"),
        (f"/tunings/{stored['tuning']}", f"Tuning {stored['tuning']}"),
        ("/thesis", "The thesis, reproduced"),
        ("/campaigns/1", "Campaign 1"),
    ]


def test_each_view_opens_from_its_url(page, server, stored, screenshot):
    for path, heading in views(stored):
        page.goto(server.url(path))
        page.wait_for_selector("main h1")
        assert page.inner_text("main h1").startswith(heading), path
        page.wait_for_load_state("networkidle")
        assert page.locator("main .notice-error").count() == 0, (path, page.inner_text("main"))
        name = path.strip("/").split("?")[0].replace("/", "-") or "root"
        screenshot(page, f"view-{name}")


def test_the_runs_filter_is_kept_in_the_address(page, server, stored):
    page.goto(server.url("/runs?controller=bsc_npid"))
    page.wait_for_selector("[data-table=runs] tbody tr")
    controllers = page.eval_on_selector_all("[data-table=runs] tbody tr td:nth-child(4)", "cells => cells.map(c => c.textContent.trim())")
    assert controllers and set(controllers) == {"BSC+NPID"}
    page.click("button[data-sort=rms_epose]")
    page.wait_for_url("**/runs?*sort=rms_epose*")
    assert "controller=bsc_npid" in page.url


def test_selected_runs_open_in_the_compare_view(page, server, stored):
    page.goto(server.url("/runs?limit=200"))  # the session's early runs, whatever the other tests stored since
    for run in stored["runs"][:2]:
        page.check(f"tr[data-run='{run}'] input[type=checkbox]")
    page.click("button[data-action=compare]")
    page.wait_for_url("**/compare?runs=*")
    assert sorted(map(int, page.url.split("runs=")[1].split(","))) == sorted(stored["runs"][:2])
    page.wait_for_selector("[data-ready=true]", timeout=60_000)


def test_the_thesis_view_prints_the_thesis_values_beside_ours(page, server, screenshot):
    printed = tomllib.loads(TABLES.read_text())
    page.goto(server.url("/thesis"))
    page.wait_for_selector("[data-thesis-table='5.11']", timeout=120_000)
    table = page.locator("[data-thesis-table='5.11']")
    text = table.inner_text()
    for row in (r for r in printed["row"] if r["table"] == "5.11"):
        for value in row["thesis"]:
            assert f"{value:g}" in text  # the printed values of Table 5.11, as in tables.toml
    headlines = page.locator("[data-table=headlines]").inner_text()
    for headline in printed["headline"]:
        assert f"{headline['thesis']:.2f} %" in headlines
    screenshot(page, "thesis")


def test_an_unknown_job_says_so(page, server):
    page.goto(server.url("/jobs/999999"))
    page.wait_for_selector("main .notice-error")
    assert "no job 999999" in page.inner_text("main .notice-error")


def test_a_run_is_renamed_tagged_and_deleted_from_the_table(page, server):
    (run,) = server.simulate({**SHORT_LINEAR, "duration": 1.75, "name": "to edit"}, ["bsc_pid"])
    page.goto(server.url("/runs"))
    row = page.locator(f"tr[data-run='{run}']")
    row.locator("[data-action=edit]").click()
    form = page.locator(f"form.edit-form[data-run='{run}']")
    form.locator("input[name=name]").fill("renamed in the table")
    form.locator("input[name=tags]").fill("alpha, beta")
    form.locator("textarea[name=notes]").fill("a note")
    form.locator("button[type=submit]").click()
    page.wait_for_function(f"() => document.querySelector(\"tr[data-run='{run}'] .run-name\")?.textContent === 'renamed in the table'")
    stored = server.run(run)
    assert (stored["name"], stored["tags"], stored["notes"]) == ("renamed in the table", ["alpha", "beta"], "a note")

    page.goto(server.url("/runs?tag=beta"))
    page.wait_for_selector(f"tr[data-run='{run}']")  # the table is filled after the page loads
    assert page.locator("[data-table=runs] tbody tr").count() == 1
    page.locator(f"tr[data-run='{run}'] [data-action=delete]").click()
    page.locator("dialog.deletion-dialog [data-action=confirm-delete]:not([disabled])").click()
    page.wait_for_selector("main .notice-info")  # no run carries the tag any more
    assert server.http.get(f"/api/runs/{run}").status_code == 404
