"""Campaign pages: samples done of all and the time left while a campaign runs and cancel stopping it, the metric
against each drawn parameter, a log axis for sweeps over positive values, a preset edited before it runs,
Markdown downloads."""

from __future__ import annotations

import re

import pytest

LONG = {"name": "browser long Monte Carlo", "base": {"duration": 10.0}, "samples": 3000, "seed": 4,
        "vary": {"plant": {"mass": {"within_percent": 10}}}}
POSITIVE_SWEEP = {"name": "browser mass sweep", "base": {"duration": 1.0},
                  "vary": {"plant": {"mass": {"values": [60.0, 120.0, 240.0, 480.0]}}}}
PROGRESS = re.compile(r"^(\d+) of 3000 samples \((\d+) of 9000 simulations\) · elapsed [\d.]+ s"
                      r" · (about .+ left \(an estimate from the rate so far\)|finishing)$")


def test_a_running_campaign_shows_samples_done_and_the_time_left_and_cancel_stops_it(page, server, screenshot):
    """One long campaign watched on its page and on its job's, then cancelled from its page."""
    body = server.submit_campaign(LONG)
    try:
        page.goto(server.url(f"/campaigns/{body['campaign_id']}"))
        line = page.locator(".campaign-progress [data-progress=samples]")
        line.wait_for(timeout=60_000)
        page.wait_for_function("() => Number(document.querySelector('.campaign-progress').dataset.samplesDone) > 0",
                               timeout=60_000)
        found = PROGRESS.match(line.inner_text())
        assert found, line.inner_text()
        samples, simulations = int(found.group(1)), int(found.group(2))
        assert samples == simulations // 3  # three controllers on every sample
        screenshot(page, "campaign-running-progress")

        page.goto(server.url(f"/jobs/{body['job']['id']}"))
        job_line = page.locator(".campaign-progress [data-progress=samples]")
        job_line.wait_for(timeout=30_000)
        assert PROGRESS.match(job_line.inner_text()), job_line.inner_text()

        page.goto(server.url(f"/campaigns/{body['campaign_id']}"))
        page.wait_for_function("() => { const bar = document.querySelector('.progress');"
                               " return bar && Number(bar.getAttribute('aria-valuenow')) > 0; }", timeout=60_000)
        page.click("[data-action=cancel]")
        page.wait_for_selector(".view-head [data-status=cancelled]", timeout=30_000)
        assert server.wait(body["job"]["id"])["status"] == "cancelled"
        assert page.locator("[data-action=cancel]").is_hidden()
        assert "Cancelled after" in page.inner_text("main")
    finally:
        server.http.post(f"/api/jobs/{body['job']['id']}/cancel", json={})
        server.wait(body["job"]["id"])


def test_a_monte_carlo_draws_the_metric_against_each_drawn_parameter(page, server, monte_carlo, screenshot):
    page.goto(server.url(f"/campaigns/{monte_carlo['id']}"))
    page.wait_for_selector("[data-results=ready]")
    traces = page.evaluate("name => document.querySelector(`[data-figure=${name}]`).data"
                           ".map(t => ({x: t.x, y: t.y, meta: t.meta, name: t.name}))", "campaign-scatter")
    metric = monte_carlo["summary"]["metric"]
    drawn = [q["name"] for q in monte_carlo["summary"]["quantities"] if not q["grid"]]
    assert sorted({t["meta"]["parameter"] for t in traces}) == sorted(drawn) and len(drawn) == 3
    rows = server.http.get(f"/api/campaigns/{monte_carlo['id']}/samples", params={"limit": 1000}).json()["items"]
    for trace in traces:  # each point is a stored sample's drawn value and its metric
        slot, name = trace["meta"]["slot"], trace["meta"]["parameter"]
        kept = [r for r in rows if r["metrics"][slot] and not r["metrics"][slot]["diverged"]]
        assert trace["x"] == pytest.approx([r["parameters"][name] for r in kept])
        assert trace["y"] == pytest.approx([r["metrics"][slot][metric] for r in kept])
    page.click("[data-figure=campaign-scatter] ~ p [data-action=log-x]")
    page.wait_for_function("() => document.querySelector('[data-figure=campaign-scatter]').layout.xaxis.type === 'log'")
    screenshot(page, "campaign-monte-carlo-scatter")


def test_a_sweep_over_positive_values_offers_a_log_axis_and_one_through_zero_does_not(page, server, screenshot):
    positive = server.finished_campaign(POSITIVE_SWEEP)
    page.goto(server.url(f"/campaigns/{positive['id']}"))
    page.wait_for_selector("[data-results=ready]")
    toggle = page.locator("[data-figure=campaign-sweep] ~ p [data-action=log-x]")
    assert page.evaluate("() => document.querySelector('[data-figure=campaign-sweep]').layout.xaxis.type") != "log"
    toggle.click()
    page.wait_for_function("() => document.querySelector('[data-figure=campaign-sweep]').layout.xaxis.type === 'log'")
    assert toggle.get_attribute("aria-pressed") == "true"
    page.click("[data-action=relative]")  # another look keeps the log axis
    page.wait_for_function("() => document.querySelector('[data-figure=campaign-sweep]').data[0].y[0] !== undefined")
    assert page.evaluate("() => document.querySelector('[data-figure=campaign-sweep]').layout.xaxis.type") == "log"
    screenshot(page, "campaign-sweep-log-axis")

    through_zero = server.finished_campaign({"name": "browser zero sweep", "base": {"duration": 1.0},
                                             "vary": {"disturbance": {"amplitude": {"values": [0.0, 4.0]}}}})
    page.goto(server.url(f"/campaigns/{through_zero['id']}"))
    page.wait_for_selector("[data-results=ready]")
    assert page.locator("[data-action=log-x]").count() == 0


def test_a_preset_is_edited_before_it_runs_and_refused_values_are_named_by_their_field(page, server, screenshot):
    page.goto(server.url("/campaigns"))
    page.click("tr[data-preset=monte-carlo-linear] [data-action=edit-preset]")
    editor = page.locator("[data-editor=monte-carlo-linear]")
    editor.wait_for()
    editor.locator("[data-field='spec.samples'] input").fill("0")
    editor.locator("[data-field='spec.vary.initial_pose.x.uniform'] input").fill("3, 1")
    editor.locator("[data-action=run-edited]").click()
    page.wait_for_selector("[data-editor=monte-carlo-linear] .field-error")
    invalid = page.eval_on_selector_all("[data-editor=monte-carlo-linear] [aria-invalid=true]",
                                        "els => els.map(e => e.closest('[data-field]').dataset.field)")
    assert "spec.samples" in invalid or "spec.vary.initial_pose.x.uniform" in invalid
    errors = editor.locator(".field-error").all_inner_texts()
    assert any("(got 0)" in e or "(got [3,1])" in e for e in errors), errors
    screenshot(page, "campaign-preset-edit-refused")

    editor.locator("[data-field='spec.samples'] input").fill("12")
    editor.locator("[data-field='spec.seed'] input").fill("5")
    editor.locator("[data-field='spec.vary.initial_pose.x.uniform'] input").fill("0.5, 1.5")
    editor.locator("[data-action=run-edited]").click()
    page.wait_for_url(re.compile(r".*/campaigns/\d+$"))
    campaign = server.campaign(int(page.url.rsplit("/", 1)[1]))
    try:
        assert (campaign["spec"]["samples"], campaign["seed"]) == (12, 5)
        assert campaign["spec"]["vary"]["initial_pose"]["x"] == {"uniform": [0.5, 1.5]}
        assert campaign["total"] == 12 * 3
    finally:
        server.wait(campaign["job_id"])


def test_campaign_tables_download_as_markdown_too(page, server, monte_carlo):
    page.goto(server.url(f"/campaigns/{monte_carlo['id']}"))
    page.wait_for_selector("[data-results=ready]")
    with page.expect_download() as caught:
        page.click("a[data-download=summary-markdown]")
    content = open(caught.value.path(), "rb").read()
    assert content == server.http.get(f"/api/campaigns/{monte_carlo['id']}/export",
                                      params={"table": "summary", "format": "markdown"}).content
    assert content.startswith(b"|") or b"\n|" in content
