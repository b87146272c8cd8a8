"""Benchmarks from the browser: the nav entry and index page, the start form with its cost estimate, a benchmark
started from it (a suite scenario and a TurtleBot3 preset scenario of the user's own), its page and its results
in plain words — the sentences the API serves, computed in Python."""

from __future__ import annotations

import json
import re

CURRENT = "() => [...document.querySelectorAll('.mainnav a[aria-current=page]')].map(a => a.dataset.section)"
MINE = {"name": "my burger", "robot": "turtlebot3_burger", "as_built": True, "duration": 1.0,
        "trajectory": {"type": "circle", "radius": 0.3, "omega": 0.4}}


def test_a_benchmark_started_from_the_form_shows_its_results_in_words(page, server, screenshot):
    page.goto(server.url("/runs"))
    page.click(".mainnav a[data-section=benchmarks]")
    page.wait_for_selector("[data-action=new-benchmark]")
    assert page.evaluate(CURRENT) == ["benchmarks"] and page.inner_text("main h1") == "Benchmarks"
    page.click("[data-action=new-benchmark]")
    page.wait_for_selector("form.benchmark-form")
    assert page.evaluate(CURRENT) == ["benchmarks"]
    for name in ("bsc", "bsc_pid", "bsc_npid"):  # two controllers, one suite scenario, one of the user's own
        page.set_checked(f"input[name=controllers][value={name}]", name != "bsc_pid")
    page.set_checked("input[name=scenarios][value=circle]", False)
    page.fill("textarea[name=scenario-json]", json.dumps(MINE))
    page.click("[data-action=add-json]")
    assert page.inner_text("[data-role=own-scenarios]").startswith("my burger")
    page.set_checked("input[name=optimizers][value=ga]", False)  # de and random
    for key, value in (("budget", "10"), ("population", "5"), ("seeds", "2"), ("name", "from the form")):
        page.fill(f"input[name={key}]", value)
    page.click("[data-action=estimate]")
    text = page.locator("[data-role=estimate-text]").inner_text(timeout=60_000)
    assert text.startswith("16 tunings, 160 simulations") and "CPU time" in text  # 2 × 2 × 2 × 2
    screenshot(page, "benchmark-form")
    page.click("[data-action=start-benchmark]")
    page.wait_for_url(re.compile(r".*/benchmarks/\d+$"), wait_until="commit", timeout=30_000)
    benchmark_id = int(page.url.rstrip("/").rsplit("/", 1)[1])
    assert page.evaluate(CURRENT) == ["benchmarks"]
    page.wait_for_function("() => document.querySelector('.badge')?.textContent === 'succeeded'"
                           " && document.querySelector('[data-results=ready]')", timeout=180_000)
    served = server.http.get(f"/api/benchmarks/{benchmark_id}").json()
    assert served["spec"]["scenarios"] == ["linear-origin", "my burger"]
    sentences = page.locator("[data-role=findings] li").all_inner_texts()
    assert sentences == [f["text"] for f in served["report"]["findings"]] and sentences
    assert any(s.startswith("On my burger, ") for s in sentences)
    assert page.locator("[data-table=leaderboard] tr[data-scenario='my burger'] td").count() == 2
    screenshot(page, "benchmark-findings")
    page.goto(server.url("/benchmarks"))
    row = page.locator(f"[data-table=benchmarks] tr[data-benchmark='{benchmark_id}']")
    assert "from the form" in row.inner_text() and "16 of 16" in row.inner_text()
