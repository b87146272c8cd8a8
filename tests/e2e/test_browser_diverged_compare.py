"""The compare view of a 50-Hz run that diverges before the default window starts: the time axes start at 0
and say so, its errors are in view, it is never ranked best, and why it failed is said in words."""

from __future__ import annotations

from wmrlab.core import controllers

# 4 s: the default window would start at 0.4 s; at 50 Hz the thesis's BSC diverges within a third of a second.
LINEAR = {"duration": 4.0, "trajectory": {"type": "linear"}}


def test_a_50_hz_diverging_run_is_shown_from_0_and_not_ranked_best(page, server, screenshot):
    diverged = server.simulate({**LINEAR, "control": {"rate": 50.0}}, ["bsc"])[0]
    tracked = server.simulate(LINEAR, ["bsc_npid"])[0]
    run = server.run(diverged)
    assert run["diverged"] and run["diverged_at"] < 0.4

    page.goto(server.url(f"/compare?runs={diverged},{tracked}"))
    page.wait_for_selector("[data-ready=true]", timeout=60_000)
    note = page.inner_text("[data-note=window-start]")
    assert f"#{diverged} at {run['diverged_at']:.3g} s" in note and "start at 0" in note
    start, end = page.evaluate("() => document.querySelector('[data-figure=errors]').layout.xaxis.range")
    assert start == 0 and end == LINEAR["duration"]
    # its e_x trace lies in view: samples before it diverged, inside the window
    times = page.evaluate(f"""() => document.querySelector('[data-figure=errors]').data
        .filter(t => t.meta && t.meta.run === {diverged} && t.meta.panel === 'e_x [m]')[0].x""")
    assert len(times) > 10 and min(times) <= 0.05 and max(times) <= run["diverged_at"] + 1e-9

    row = page.locator(f"[data-table=metrics] tr[data-run='{diverged}']")
    assert row.locator("td.best").count() == 0 and "diverged at" in row.inner_text()
    assert page.locator(f"[data-table=metrics] tr[data-run='{tracked}'] td.best").count() > 0

    said = page.locator(f"[data-verdicts='{diverged}']")
    diverged_text = said.locator("[data-verdict=diverged]").inner_text()
    assert diverged_text.startswith(f"diverged at t = {run['diverged_at']:g} s")
    k2 = controllers.get("bsc").gain("k2").default
    assert f"k2·T = {k2 / 50:.4g}" in said.locator("[data-verdict=sample_rate]").inner_text()
    # continuous, it tracks: at most the thesis's start-up torque beyond Table 3.1's limit is said
    kinds = page.eval_on_selector_all(f"[data-verdicts='{tracked}'] [data-verdict]",
                                      "els => els.map(e => e.dataset.verdict)")
    assert set(kinds) <= {"torque"}
    screenshot(page, "compare-diverged-50-hz")
