"""Honest warnings: torques beyond the actuators' limit flagged in the runs table, the compare header and the
job page, ±τ_max in the torque panel, "lost tracking" beside "diverged", metric definitions as tooltips."""

from __future__ import annotations

import pytest

LINEAR = {"duration": 2.0, "trajectory": {"type": "linear"}}


@pytest.fixture(scope="module")
def pair(server):
    """The thesis's BSC+NPID as it is (kN·m) and saturated at Table 3.1's 20.45 N·m (within it, lost)."""
    free = server.simulate_job({**LINEAR, "name": "free"}, ["bsc_npid"])
    limited = server.simulate_job({**LINEAR, "name": "limited", "robot": {"torque_limit": 20.45}},
                                  ["bsc_npid"])
    return {"free": free, "limited": limited, "runs": [free["run_ids"][0], limited["run_ids"][0]]}


def test_the_runs_table_flags_the_torque_and_the_lost_tracking(page, server, pair, screenshot):
    free, limited = pair["runs"]
    page.goto(server.url("/runs?limit=200"))  # the pair may be runs stored early in the session
    page.locator(f"tr[data-run='{limited}']").wait_for()
    flag = page.locator(f"tr[data-run='{free}'] [data-warning=torque]")
    assert "× τ_max" in flag.inner_text() and "20.45 N·m (Table 3.1 τ_max)" in flag.get_attribute("title")
    assert page.locator(f"tr[data-run='{limited}'] [data-warning=torque]").count() == 0
    assert page.locator(f"tr[data-run='{free}'] [data-state]").get_attribute("data-state") == "tracks"
    assert page.locator(f"tr[data-run='{limited}'] [data-state]").get_attribute("data-state") == "lost"
    page.wait_for_function("() => document.querySelector('th[data-metric=settling_time]').title.includes('not ranked')")
    assert "eq. 4.70" in page.locator("th[data-metric=itae]").get_attribute("title")
    screenshot(page, "warnings-runs")


def test_the_compare_header_and_the_torque_panel_say_it(page, server, pair, screenshot):
    free, limited = pair["runs"]
    page.goto(server.url(f"/compare?runs={free},{limited}"))
    page.wait_for_selector("[data-ready=true]", timeout=60_000)
    torque = page.locator(".notice [data-warning=torque]").inner_text()
    assert f"#{free}" in torque and f"#{limited}" not in torque and "not physically possible" in torque
    assert f"#{limited}" in page.locator(".notice [data-warning=lost]").inner_text()
    limits = page.evaluate("""() => document.querySelector('[data-figure=torques]').data
        .filter(t => t.meta && t.meta.role === 'limit').map(t => t.y[0])""")
    assert sorted(limits) == [-20.45, -20.45, 20.45, 20.45]  # ±τ_max in both panels (one limit shared)
    # The settling time and the time of the peak are not ranked: no best marked in their columns.
    assert page.locator("[data-table=metrics] td.best[data-metric=settling_time]").count() == 0
    assert page.locator("[data-table=metrics] td.best[data-metric=rms_epose]").count() == 1
    screenshot(page, "warnings-compare")


def test_the_job_page_flags_a_thesis_gains_run_and_not_a_run_within_limits(page, server, pair):
    server.open_job(page, pair["free"]["id"])
    assert page.locator(".notice [data-warning=torque]").count() == 1
    server.open_job(page, pair["limited"]["id"])
    assert page.locator(".notice [data-warning=torque]").count() == 0
    assert page.locator("[data-table=job-runs] [data-state=lost]").count() == 1


def test_itae_across_durations_warns(page, server, pair):
    longer = server.simulate({**LINEAR, "duration": 3.0, "name": "longer"}, ["bsc_npid"])[0]
    page.goto(server.url(f"/compare?runs={pair['runs'][0]},{longer}"))
    page.wait_for_selector("[data-ready=true]", timeout=60_000)
    assert "2 s, 3 s" in page.locator("[data-warning=itae-duration]").inner_text()
