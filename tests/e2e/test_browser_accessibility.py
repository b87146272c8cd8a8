"""Accessibility basics: focus on the first invalid field (aria-invalid), a skip link, aria-current in the
navigation (the right item on job, tuning and compare pages), plot mode bars out of the tab order."""

from __future__ import annotations

import re

from tests.e2e.scenarios import SHORT_LINEAR

CURRENT = "() => [...document.querySelectorAll('.mainnav a[aria-current=page]')].map(a => a.dataset.section)"


def test_focus_moves_to_the_first_invalid_field(page, server):
    page.goto(server.url("/new"))
    page.wait_for_selector("form.experiment-form")
    page.get_by_role("button", name="only BSC", exact=True).click()
    page.fill("[data-field='dt'] input", "0.5")  # dt <= 0.1
    page.click("button[data-action=submit]")
    page.locator("[data-field='dt'] .field-error").wait_for()
    focused = page.evaluate("() => [document.activeElement.closest('[data-field]')?.dataset.field,"
                            " document.activeElement.getAttribute('aria-invalid'),"
                            " document.getElementById(document.activeElement.getAttribute('aria-describedby'))?.textContent]")
    assert focused[0] == "dt" and focused[1] == "true" and "0.1" in focused[2]
    page.fill("[data-field='dt'] input", "0.001")
    page.fill(".gains-table[data-controller=bsc] [data-field='gains.kx'] input", "-3")
    page.click("button[data-action=submit]")
    page.locator(".gains-table[data-controller=bsc] [data-field='gains.kx'] .field-error").wait_for()
    assert page.locator("[aria-invalid=true]").count() == 1  # dt's mark is cleared with its message
    assert page.evaluate("() => document.activeElement.closest('[data-field]').dataset.field") == "gains.kx"


def test_a_skip_link_and_the_current_section(page, server):
    runs = server.simulate({**SHORT_LINEAR, "name": "a11y"}, ["bsc", "bsc_npid"])
    job = server.run(runs[0])["job_id"]
    page.goto(server.url("/runs"))
    page.keyboard.press("Tab")
    assert page.evaluate("() => document.activeElement.classList.contains('skip-link')")
    page.keyboard.press("Enter")
    assert page.evaluate("() => document.activeElement.id") == "view"
    assert page.evaluate(CURRENT) == ["runs"]
    page.goto(server.url(f"/compare?runs={runs[0]},{runs[1]}"))
    page.wait_for_selector("[data-ready=true]", timeout=60_000)
    assert page.evaluate(CURRENT) == ["runs"]
    tabbable = page.evaluate("() => [...document.querySelectorAll('.modebar-btn')].filter(b => b.tabIndex >= 0).length")
    assert tabbable == 0 and page.locator(".modebar-btn").count() > 0
    server.open_job(page, job)
    assert page.evaluate(CURRENT) == ["jobs"]
    assert re.search(r"/jobs/\d+$", page.url)
