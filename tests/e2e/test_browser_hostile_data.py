"""Names, tags and notes are data: markup in them is shown as text and never runs."""

from __future__ import annotations

from tests.e2e.scenarios import SHORT_LINEAR

NAME = '<img src=x onerror="window.__xss=1"><b>bold</b>'
TAG = "<script>window.__xss=2</script>"
NOTES = '<iframe src="javascript:window.__xss=3"></iframe>'

INJECTED = """() => ({
    flag: window.__xss === undefined ? null : window.__xss,
    img: document.querySelectorAll('main img').length,
    script: document.querySelectorAll('main script').length,
    iframe: document.querySelectorAll('iframe').length,
    bold: document.querySelectorAll('main b').length,
})"""


def test_markup_in_a_run_name_shows_as_text(page, server, screenshot):
    first, second = server.simulate({**SHORT_LINEAR, "name": NAME, "duration": 1.5}, ["bsc", "bsc_pid"])
    response = server.http.patch(f"/api/runs/{first}", json={"name": NAME, "tags": [TAG], "notes": NOTES})
    assert response.status_code == 200, response.text

    page.goto(server.url("/runs"))
    row = page.locator(f"tr[data-run='{first}']")
    row.wait_for()
    assert row.locator(".run-name").inner_text() == NAME
    assert row.locator(".tag").inner_text() == TAG
    assert row.locator(".run-notes").inner_text() == NOTES
    page.wait_for_timeout(300)
    assert page.evaluate(INJECTED) == {"flag": None, "img": 0, "script": 0, "iframe": 0, "bold": 0}
    screenshot(page, "hostile-runs")

    page.goto(server.url(f"/compare?runs={first},{second}"))
    page.wait_for_selector("[data-ready=true]", timeout=60_000)
    assert page.locator(f".chip[data-run='{first}'] .chip-name").inner_text() == NAME
    assert page.evaluate(INJECTED) == {"flag": None, "img": 0, "script": 0, "iframe": 0, "bold": 0}
    screenshot(page, "hostile-compare")


def test_markup_in_a_scenario_name_shows_as_text_on_the_job_page(page, server):
    job = server.submit({"kind": "simulate", "scenario": {**SHORT_LINEAR, "name": NAME, "duration": 1.25},
                         "controllers": ["bsc_npid"]})
    page.goto(server.url(f"/jobs/{job['id']}"))
    page.wait_for_selector(".run-links li", timeout=60_000)
    assert NAME in page.inner_text("main")
    assert page.evaluate(INJECTED) == {"flag": None, "img": 0, "script": 0, "iframe": 0, "bold": 0}


LINK_LABEL = '<a href="https://example.org/">evil</a>'


def test_markup_in_campaign_labels_reaches_the_figures_as_text(page, server, screenshot):
    spec = {"name": "hostile labels", "base": {"duration": 1.0, "trajectory": {"type": "linear"}},
            "vary": {"disturbance": {"amplitude": {"values": [0.0, 4.0]}}},
            "controllers": [{"controller": "bsc", "label": LINK_LABEL}, {"controller": "bsc_npid", "label": "<b>bold</b>"}]}
    campaign = server.finished_campaign(spec)
    page.goto(server.url(f"/campaigns/{campaign['id']}"))
    page.wait_for_selector("[data-figure=campaign-sweep] .legendtext")
    found = page.evaluate("""() => {
        const svg = [...document.querySelectorAll('[data-figure] svg')];
        return {links: svg.flatMap(s => [...s.querySelectorAll('a')]).length,
                bold: svg.flatMap(s => [...s.querySelectorAll('text b, tspan[style*="bold"]')]).length,
                legend: [...document.querySelectorAll('[data-figure=campaign-sweep] .legendtext')].map(t => t.textContent)};
    }""")
    assert found["links"] == 0 and found["bold"] == 0
    assert found["legend"] == [LINK_LABEL, "<b>bold</b>"]
    screenshot(page, "hostile-campaign-labels")
