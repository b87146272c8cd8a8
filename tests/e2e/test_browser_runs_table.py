"""The runs table with many runs, in Chromium: ticks survive paging, search and a metric range narrow it on the
server, bulk tag, the column chooser (remembered), sticky leading columns, and a deleted run gone from every
view (the table, the compare view, its job's page)."""

from __future__ import annotations

import pytest

from tests.e2e.scenarios import CONTROLLERS

WORD = "pagingfixture"
TABLE_ROWS = "[data-table=runs] tbody tr[data-run]"


def row_ids(page) -> list[int]:
    return page.eval_on_selector_all(TABLE_ROWS, "rows => rows.map(r => Number(r.dataset.run))")


@pytest.fixture(scope="module")
def many(server):
    """27 runs (nine jobs of the three controllers) named with WORD, more than one page of 25."""
    ids = []
    for i in range(9):
        scenario = {"name": f"{WORD} {i}", "duration": 0.25 + 0.05 * i, "trajectory": {"type": "linear"}}
        ids += server.simulate(scenario, CONTROLLERS, force=True)
    return ids


def test_ticks_survive_paging(page, server, many, screenshot):
    page.goto(server.url(f"/runs?q={WORD}&limit=25"))
    page.wait_for_selector(TABLE_ROWS)
    first_page = row_ids(page)
    assert len(first_page) == 25 and set(first_page) <= set(many)
    page.check(f"tr[data-run='{first_page[3]}'] input[type=checkbox]")
    page.click("[data-action=next-page]")
    page.wait_for_url("**offset=25*")
    page.wait_for_function("n => document.querySelectorAll(\"[data-table=runs] tbody tr[data-run]\").length === n", arg=2)
    second_page = row_ids(page)
    assert not set(second_page) & set(first_page) and set(second_page) <= set(many)
    page.check("[data-action=select-page]")  # every run of this page
    assert page.inner_text("[data-role=selected-count]") == f"{1 + len(second_page)} selected"
    page.uncheck("[data-action=select-page]")
    assert page.inner_text("[data-role=selected-count]") == "1 selected"
    page.check(f"tr[data-run='{second_page[0]}'] input[type=checkbox]")
    assert page.inner_text("[data-role=selected-count]") == "2 selected"
    page.click("[data-action=previous-page]")
    page.wait_for_selector(f"tr[data-run='{first_page[0]}']")
    assert page.is_checked(f"tr[data-run='{first_page[3]}'] input[type=checkbox]")
    assert page.inner_text("[data-role=selected-count]") == "2 selected"
    screenshot(page, "runs-ticks-across-pages", full_page=False)
    page.click("button[data-action=compare]")
    page.wait_for_url("**/compare?runs=*")
    assert sorted(map(int, page.url.split("runs=")[1].split(","))) == sorted([first_page[3], second_page[0]])
    page.goto(server.url("/runs"))
    page.wait_for_selector(TABLE_ROWS)
    page.click("[data-action=clear-selection]")
    assert page.inner_text("[data-role=selected-count]") == "0 selected"
    assert page.locator("button[data-action=compare]").is_disabled()


def test_search_and_a_metric_range_narrow_the_table(page, server, many):
    page.goto(server.url("/runs"))
    page.wait_for_selector(TABLE_ROWS)
    page.fill("input[name=q]", f"{WORD} 4")
    page.click("form.filters button[type=submit]")
    page.wait_for_url("**q=*")
    page.wait_for_function("() => document.querySelectorAll(\"[data-table=runs] tbody tr[data-run]\").length === 3")
    named = server.read("/api/runs", q=f"{WORD} 4")["items"]
    assert sorted(row_ids(page)) == sorted(r["id"] for r in named)

    listed = server.read("/api/runs", q=WORD, limit=100)["items"]
    values = sorted(r["metrics"]["rms_epose"] for r in listed)
    low, high = values[5], values[15]
    expected = sorted(r["id"] for r in listed if low <= r["metrics"]["rms_epose"] <= high)
    page.fill("input[name=q]", WORD)
    page.select_option("select[name=range_key]", "rms_epose")
    page.fill("input[name=range_min]", repr(low))
    page.fill("input[name=range_max]", repr(high))
    page.click("form.filters button[type=submit]")
    page.wait_for_url("**range=rms_epose*")
    page.wait_for_function("n => document.querySelectorAll(\"[data-table=runs] tbody tr[data-run]\").length === n",
                           arg=len(expected))
    assert sorted(row_ids(page)) == expected and 11 <= len(expected) < len(listed)


def test_bulk_tag_tags_every_ticked_run(page, server, many):
    page.goto(server.url(f"/runs?q={WORD}&limit=50"))
    page.wait_for_selector(TABLE_ROWS)
    chosen = row_ids(page)[:3]
    for run in chosen:
        page.check(f"tr[data-run='{run}'] input[type=checkbox]")
    page.fill("input[name=bulk_tag]", "figure-7")
    page.click("[data-action=bulk-tag]")
    page.wait_for_function("() => document.querySelectorAll(\"[data-table=runs] .tag\").length >= 3")
    for run in chosen:
        assert "figure-7" in page.inner_text(f"tr[data-run='{run}'] td.tags")
    tagged = server.read("/api/runs", tag="figure-7")["items"]
    assert sorted(r["id"] for r in tagged) == sorted(chosen)


def test_edits_open_in_a_side_panel_beside_the_table(page, server, many, screenshot):
    page.goto(server.url(f"/runs?q={WORD}"))
    page.wait_for_selector(TABLE_ROWS)
    run = row_ids(page)[0]
    page.click(f"tr[data-run='{run}'] [data-action=edit]")
    panel = page.locator("aside.side-panel[data-panel=edit]")
    panel.wait_for()
    box = panel.bounding_box()
    assert box["x"] + box["width"] == pytest.approx(page.viewport_size["width"], abs=2)  # at the right edge
    assert page.locator(TABLE_ROWS).first.is_visible()
    # "BSC+NPID, pagingfixture 8": each run of a named scenario is named for its controller.
    assert WORD in panel.locator(f"form.edit-form[data-run='{run}'] input[name=name]").input_value()
    screenshot(page, "runs-edit-panel", full_page=False)
    page.keyboard.press("Escape")
    assert page.locator("aside.side-panel").count() == 0
    assert page.evaluate("() => [document.activeElement.dataset.action,"
                         " document.activeElement.closest('tr')?.dataset.run]") == ["edit", str(run)]


def test_the_column_chooser_hides_a_column_and_remembers_it(page, server, many, screenshot):
    page.goto(server.url(f"/runs?q={WORD}"))
    page.wait_for_selector(TABLE_ROWS)
    assert page.locator("th[data-column=controller]").count() == 1
    page.click("details[data-role=columns] summary")
    page.uncheck("details[data-role=columns] input[name=controller]")
    assert page.locator("th[data-column=controller]").count() == 0
    assert page.locator("th[data-column=actuator]").count() == 1  # the layers have their columns
    page.reload()
    page.wait_for_selector(TABLE_ROWS)
    assert page.locator("th[data-column=controller]").count() == 0
    # the leading columns stay in view when the table scrolls sideways
    page.eval_on_selector(".runs-wrap", "w => { w.scrollLeft = 2000; }")
    wrap_left = page.eval_on_selector(".runs-wrap", "w => w.getBoundingClientRect().left")
    name_left = page.eval_on_selector(f"{TABLE_ROWS} td.sticky-name", "c => c.getBoundingClientRect().left")
    assert page.eval_on_selector(".runs-wrap", "w => w.scrollLeft") > 0
    assert 0 < name_left - wrap_left < 200
    screenshot(page, "runs-columns-sticky", full_page=False)
    page.click("details[data-role=columns] summary")
    page.click("details[data-role=columns] button.link")  # show all
    assert page.locator("th[data-column=controller]").count() == 1


def test_a_deleted_run_is_gone_from_every_view(page, server, screenshot):
    runs = server.simulate({"name": "deleted everywhere", "duration": 0.4, "trajectory": {"type": "linear"}},
                           ["bsc", "bsc_npid"], force=True)
    job = server.run(runs[0])["job_id"]
    doomed, kept = runs
    page.goto(server.url("/runs?q=deleted%20everywhere"))
    page.wait_for_selector(f"tr[data-run='{doomed}']")
    page.check(f"tr[data-run='{doomed}'] input[type=checkbox]")
    page.click("[data-action=bulk-delete]")
    dialog = page.locator("dialog.deletion-dialog")
    dialog.locator("[data-role=summary]").wait_for()
    assert dialog.locator("[data-role=summary]").inner_text().startswith(f"Deletes run {doomed}: 1 run, 1 time series.")
    assert "1 job" in dialog.locator("[data-side=keeps]").inner_text()
    screenshot(page, "runs-delete-dialog", full_page=False)
    dialog.locator("[data-action=confirm-delete]").click()
    page.wait_for_function(f"() => !document.querySelector(\"tr[data-run='{doomed}']\")"
                           f" && document.querySelector(\"tr[data-run='{kept}']\")")
    assert row_ids(page) == [kept]
    assert page.inner_text("[data-role=selected-count]") == "0 selected"

    page.goto(server.url(f"/compare?runs={doomed},{kept}"))
    page.wait_for_selector("[data-role=deleted-runs]")
    assert str(doomed) in page.inner_text("[data-role=deleted-runs]")
    page.wait_for_selector("[data-ready=true]", timeout=60_000)
    assert page.locator("main .notice-error").count() == 0

    server.open_job(page, job)
    assert page.eval_on_selector_all("[data-table=job-runs] tbody tr", "rows => rows.map(r => Number(r.dataset.run))") == [kept]
    assert str(doomed) in page.inner_text("[data-role=deleted-runs]")
