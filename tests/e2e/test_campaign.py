"""The campaign view: live progress, a sweep's lines with bands and band table, a grid's heat maps, a Monte
Carlo's box plots, another metric, and a worst case opened as its full run in the compare view."""

from __future__ import annotations

import re
import time

import pytest

SWEEP = {
    "name": "browser sweep", "base": {"duration": 2.0, "trajectory": {"type": "linear"}}, "samples": 5, "seed": 3,
    "vary": {"disturbance": {"amplitude": {"linspace": [0.0, 12.0, 7]}}, "plant": {"mass": {"within_percent": 10}}},
    "band": {"relative": 1.02},
}
GRID = {
    "name": "browser grid", "base": {"duration": 1.0},
    "vary": {"disturbance": {"amplitude": {"values": [0.0, 6.0, 12.0]}, "frequency": {"values": [1.0, 2.0, 4.0, 8.0]}}},
}
MONTE_CARLO = {
    "name": "browser Monte Carlo", "base": {"duration": 2.0}, "samples": 40, "seed": 11,
    "vary": {"initial_pose": {"x": {"uniform": [0.0, 3.0]}, "theta": {"uniform": [0.0, 2.0]}},
             "plant": {"mass": {"within_percent": 10}}},
}
TRACES = "name => { const d = document.querySelector(`[data-figure=${name}]`); return d && d.data ? d.data : null; }"


@pytest.fixture(scope="module")
def sweep(server):
    return server.finished_campaign(SWEEP)


def test_a_sweep_shows_lines_with_bands_and_where_each_controller_leaves_the_band(page, server, sweep, screenshot):
    page.goto(server.url(f"/campaigns/{sweep['id']}"))
    page.wait_for_selector("[data-results=ready]")
    assert page.inner_text("main h1").startswith(f"Campaign {sweep['id']}: browser sweep")
    traces = page.evaluate(TRACES, "campaign-sweep")
    lines = [t for t in traces if t.get("mode") == "lines+markers"]
    assert [t["name"] for t in lines] == ["BSC", "BSC+PID", "BSC+NPID"]
    assert sum(1 for t in traces if t.get("fill") == "tonexty") == 6  # two bands per controller
    points = sweep["summary"]["points"]
    for trace, stats in zip(lines, points):  # the band's statistic (mean) along the sweep
        assert trace["x"] == [0.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.0]
        assert trace["y"] == pytest.approx(stats["mean"])
    cells = page.eval_on_selector_all("[data-table=campaign-band] tbody tr", "rows => rows.map(r => r.dataset.leavesAt)")
    expected = ["none" if c["leaves_at"] is None else f"{c['leaves_at']:g}" for c in sweep["summary"]["band"]["controllers"]]
    assert [c if c == "none" else f"{float(c):g}" for c in cells] == expected
    assert page.locator("[data-table=campaign-summary] tbody tr").count() == 3
    screenshot(page, "campaign-sweep")
    page.click("[data-action=relative]")
    page.wait_for_function("() => document.querySelector('[data-figure=campaign-sweep]').layout.yaxis.title.text"
                           ".includes('/ value at 0')")
    relative = [t for t in page.evaluate(TRACES, "campaign-sweep") if t.get("mode") == "lines+markers"]
    for trace, stats in zip(relative, points):
        assert trace["y"] == pytest.approx([v / stats["mean"][0] for v in stats["mean"]])
    limits = [t["y"][0] for t in page.evaluate(TRACES, "campaign-sweep") if t.get("line", {}).get("dash") == "dot"]
    assert limits == pytest.approx([1.02] * 3)  # the relative band is one line at 102 %
    screenshot(page, "campaign-sweep-relative")


def test_another_metric_redraws_and_is_kept_in_the_address(page, server, sweep):
    page.goto(server.url(f"/campaigns/{sweep['id']}"))
    page.wait_for_selector("[data-results=ready]")
    page.select_option("[data-control=metric]", "itae")
    page.wait_for_function("() => { const d = document.querySelector('[data-figure=campaign-sweep]');"
                           " return d && d.layout && d.layout.yaxis.title.text === 'ITAE'; }")
    assert page.url.endswith("?metric=itae")
    summary = server.campaign(sweep["id"], metric="itae")
    line = [t for t in page.evaluate(TRACES, "campaign-sweep") if t.get("mode") == "lines+markers"][2]
    assert line["y"] == pytest.approx(summary["summary"]["points"][2]["p50"])
    href = page.get_attribute("[data-download=summary-latex]", "href")
    assert "format=latex" in href and "metric=itae" in href
    assert r"\begin{tabular}" in server.http.get(href).text


def test_a_grid_shows_one_heat_map_per_controller(page, server, screenshot):
    grid = server.finished_campaign(GRID)
    page.goto(server.url(f"/campaigns/{grid['id']}"))
    page.wait_for_selector("[data-results=ready]")
    maps = page.evaluate(TRACES, "campaign-heatmap")
    assert [t["type"] for t in maps] == ["heatmap"] * 3
    mean = grid["summary"]["points"][1]["mean"]
    assert maps[1]["z"] == [mean[0:4], mean[4:8], mean[8:12]]  # rows: amplitude, columns: frequency
    assert maps[1]["x"] == ["1", "2", "4", "8"] and maps[1]["y"] == ["0", "6", "12"]
    assert maps[1]["zmin"] == min(mean) and maps[1]["zmax"] == max(mean)  # its own colour scale
    screenshot(page, "campaign-grid")
    page.click("[data-action=shared-scale]")
    page.wait_for_function("() => document.querySelector('[data-figure=campaign-heatmap]').data[0].zmax"
                           " === document.querySelector('[data-figure=campaign-heatmap]').data[2].zmax")


def test_a_monte_carlo_worst_case_opens_as_its_full_run(page, server, monte_carlo, screenshot):
    campaign = monte_carlo
    page.goto(server.url(f"/campaigns/{campaign['id']}"))
    page.wait_for_selector("[data-results=ready]")
    boxes = [t for t in page.evaluate(TRACES, "campaign-box") if t["type"] == "box"]
    stats = campaign["summary"]["controllers"][2]["statistics"]["rms_epose"]
    assert [b["name"] for b in boxes] == ["BSC", "BSC+PID", "BSC+NPID"]
    assert (boxes[2]["median"][0], boxes[2]["lowerfence"][0], boxes[2]["upperfence"][0]) == \
        pytest.approx((stats["p50"], stats["p5"], stats["p95"]))
    screenshot(page, "campaign-monte-carlo")
    worst = campaign["summary"]["controllers"][2]["worst"][0]
    page.click("[data-table=campaign-worst] tr[data-slot='2'][data-rank='0'] [data-action=open-run]")
    page.wait_for_url(re.compile(r".*/compare\?runs=\d+$"), timeout=60_000)
    page.wait_for_selector("[data-ready=true]", timeout=60_000)
    run = server.run(int(page.url.split("runs=")[1]))
    assert run["controller"] == "bsc_npid" and run["metrics"]["rms_epose"] == pytest.approx(worst["value"], rel=1e-12)
    assert run["initial_pose"][0] == worst["parameters"]["initial_pose.x"]


def test_progress_grows_while_the_campaign_runs_then_the_results_appear(page, server):
    body = server.submit_campaign({**MONTE_CARLO, "name": "watched", "samples": 3000, "seed": 12})
    page.goto(server.url(f"/campaigns/{body['campaign_id']}"))
    seen: list[int] = []
    lines: list[str] = []
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:
        value = page.get_attribute(".progress", "aria-valuenow")
        if value is not None and 0 < int(value) < 100 and (not seen or int(value) != seen[-1]):
            seen.append(int(value))
            lines.append(page.inner_text(".campaign-progress"))
        if page.locator("[data-results=ready]").count():
            break
        time.sleep(0.1)
    page.wait_for_selector("[data-results=ready]")
    assert len(seen) >= 2 and seen == sorted(seen), seen  # it moved during the run, not only at the end
    assert any(re.match(r"\d+ of 3000 samples \(\d+ of 9000 simulations\) · elapsed", text) for text in lines), lines
    assert page.locator(".view-head [data-status=succeeded]").count() == 1


def test_a_missing_campaign_says_how_to_start_one(page, server):
    page.goto(server.url("/campaigns/999999"))
    page.wait_for_selector("main .notice-info")
    assert "wmrlab campaign SPEC" in page.inner_text("main .notice-info")


def test_the_job_of_a_campaign_links_to_it(page, server, sweep):
    page.goto(server.url(f"/jobs/{sweep['job_id']}"))
    page.click("[data-action=open-campaign]")
    page.wait_for_url(f"**/campaigns/{sweep['id']}")
    page.wait_for_selector("[data-results=ready]")


def test_the_campaigns_list_runs_a_preset_and_lists_the_stored_ones(page, server, sweep):
    page.goto(server.url("/campaigns"))
    page.wait_for_selector("[data-table=campaign-presets] tbody tr")
    assert page.locator(".mainnav a.active").inner_text() == "Campaigns"
    assert page.locator(f"[data-table=campaigns] tr[data-campaign='{sweep['id']}']").count() == 1
    keys = page.eval_on_selector_all("[data-table=campaign-presets] tbody tr", "rows => rows.map(r => r.dataset.preset)")
    assert {"disturbance-linear", "disturbance-eight", "monte-carlo-linear", "robust-npid-linear"} <= set(keys)
    page.click("tr[data-preset=disturbance-linear] [data-action=run-preset]")
    page.wait_for_url(re.compile(r".*/campaigns/\d+$"))
    page.wait_for_selector("[data-results=ready]", timeout=120_000)
    rows = page.eval_on_selector_all("[data-table=campaign-band] tbody tr", "rows => rows.map(r => r.dataset.leavesAt)")
    campaign_id = int(page.url.rsplit("/", 1)[1])
    band = server.campaign(campaign_id)["summary"]["band"]
    assert rows == ["none" if c["leaves_at"] is None else f"{c['leaves_at']:g}" for c in band["controllers"]]
