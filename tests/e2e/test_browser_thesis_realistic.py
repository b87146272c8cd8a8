"""The thesis on the machine (/thesis/realistic): Tables 5.10–5.15 with the DC motors and a sampled controller,
the thesis's and the machine-tuned gains, as the API computed them; the rankings, the downloads, the links."""

from __future__ import annotations

import re
import time

from tests.e2e.test_browser_accessibility import CURRENT


def _computed(server, rate: float = 100.0, timeout: float = 600.0) -> dict:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        response = server.http.get("/api/thesis/realistic", params={"rate": rate})
        if response.status_code == 200:
            return response.json()
        assert response.status_code == 202, response.text
        time.sleep(1.0)
    raise AssertionError(f"/api/thesis/realistic not computed within {timeout} s")


def test_the_machine_view_shows_each_table_its_survivors_and_rankings(page, server, screenshot):
    page.goto(server.url("/thesis"))
    page.click("[data-link=realistic] a")
    page.wait_for_url("**/thesis/realistic")
    assert page.inner_text("main h1") == "The thesis on the machine"
    assert page.evaluate(CURRENT) == ["realistic"]
    data = _computed(server)  # the page polls meanwhile and fills itself in
    page.wait_for_selector("[data-realistic-table='5.15']", timeout=120_000)
    for name in ("5.10", "5.11", "5.12", "5.13", "5.14", "5.15"):
        rows = [r for r in data["rows"] if r["table"] == name]
        table = page.locator(f"[data-realistic-table='{name}']")
        assert table.locator("tbody tr").count() == len(rows) == 4
        for row in rows:
            line = table.locator(f"tbody tr[data-controller='{row['controller']}'][data-gains='{row['gains']}']")
            status = "diverged at" if row["diverged"] else "lost tracking" if row["lost_tracking"] else "tracks"
            assert status in line.inner_text()
            shown = float(line.locator("[data-metric=peak_current]").inner_text())
            assert abs(shown - row["peak_current"]) <= 5e-4 * max(1.0, row["peak_current"])  # 4 significant digits
            assert line.locator("[data-metric=current_limit_time]").inner_text() == \
                f"{100 * row['current_limit_time']:.0f} %"
    for name, per_gains in data["rankings"].items():
        text = page.locator(f"[data-ranking='{name}']").inner_text()
        for labels in per_gains.values():
            assert (" < ".join(labels) if labels else "none tracks") in text
    tracks = sum(r["tracks"] for r in data["rows"] if r["gains"] == "tuned")
    assert f"tuned for the machine: {tracks} of 12 runs track" in page.inner_text("[data-summary=survivors]")
    screenshot(page, "thesis-realistic")


def test_the_machine_views_downloads_are_the_apis_tables(page, server):
    _computed(server)
    page.goto(server.url("/thesis/realistic"))
    page.wait_for_selector("[data-download=table-latex]", timeout=120_000)
    for fmt, media in (("csv", "text/csv"), ("latex", "application/x-latex"), ("markdown", "text/markdown")):
        href = page.get_attribute(f"[data-download=table-{fmt}]", "href")
        response = server.http.get(href)
        assert response.status_code == 200 and response.headers["content-type"].startswith(media)
        assert response.content == server.http.get("/api/thesis/realistic/tables",
                                                   params={"rate": 100, "format": fmt}).content
    with page.expect_download() as info:
        page.click("[data-download=table-csv]")
    assert info.value.suggested_filename == "wmrlab-thesis-realistic-100hz.csv"


_COMPARISON = re.compile(r".*/api/thesis/realistic(\?.*)?$")


def test_a_lost_answer_is_asked_again_and_a_failed_computation_can_be_computed_again(page, server):
    data = _computed(server)
    answers: list[str] = []

    def first_lost_then_busy(route):
        answers.append("lost" if not answers else "busy" if len(answers) == 1 else "served")
        if answers[-1] == "lost":
            route.abort("connectionreset")
        elif answers[-1] == "busy":
            route.fulfill(status=503, json={"detail": "busy"})
        else:
            route.continue_()

    page.route(_COMPARISON, first_lost_then_busy)
    page.goto(server.url("/thesis/realistic"))
    page.wait_for_selector(".notice-warn:has-text('asking again')")
    page.wait_for_selector("[data-realistic-table='5.15']")
    assert answers[:3] == ["lost", "busy", "served"]
    assert page.locator(".notice-warn").count() == 0

    page.unroute(_COMPARISON)
    failed = {"field": "rate", "value": 100.0, "message": "the computation failed: BrokenProcessPool: worker died"}
    page.route(_COMPARISON, lambda route: route.fulfill(status=500, json={"detail": [failed]}), times=1)
    page.reload()
    alert = page.wait_for_selector("[role=alert]")
    assert "rate: the computation failed: BrokenProcessPool: worker died" in alert.inner_text()
    page.click("[data-action=compute-again]")
    page.wait_for_selector("[data-realistic-table='5.15']")
    shown = page.locator("[data-realistic-table='5.10'] tbody tr").count()
    assert shown == sum(r["table"] == "5.10" for r in data["rows"])
