"""A tuning job's view: the convergence plot grows while the GA runs; cancel; tuned vs thesis in one click."""

from __future__ import annotations

import re
import time

# Long enough to watch while the page loads and polls (about 9 s on two quiet cores, longer under load),
# small enough for the suite.
WATCHED_SPEC = {
    "controller": "bsc_npid", "population": 20, "generations": 100, "seed": 11,
    "scenario": {"duration": 20.0, "trajectory": {"type": "linear", "vx": 1.0, "vy": 2.0}},
}

POINTS = "() => { const d = document.querySelector('[data-figure=convergence]'); return d && d.data ? d.data[0].x.length : -1; }"


def test_the_convergence_plot_gains_points_while_the_job_runs(page, server, screenshot):
    job = server.submit({"kind": "tune", "spec": WATCHED_SPEC})
    page.goto(server.url(f"/jobs/{job['id']}"))
    page.wait_for_selector("[data-figure=convergence] .main-svg")
    seen_while_running: list[int] = []
    deadline = time.monotonic() + 120
    status = job["status"]
    while time.monotonic() < deadline:
        points = page.evaluate(POINTS)
        status = server.http.get(f"/api/jobs/{job['id']}").json()["status"]
        if status == "running" and points > 0:
            seen_while_running.append(points)
            if len(set(seen_while_running)) == 2:
                screenshot(page, "tuning-running")
        if status in ("succeeded", "failed", "cancelled"):
            break
        time.sleep(0.25)
    assert status == "succeeded"
    assert len(set(seen_while_running)) >= 2, seen_while_running  # grew during the run, not only at its end
    assert seen_while_running == sorted(seen_while_running)
    # Every generation ends up on the plot: 0 (the initial population) … the last.
    page.wait_for_function(f"() => ({POINTS})() === {WATCHED_SPEC['generations'] + 1}")
    page.wait_for_selector("[data-table=best-gains]")
    screenshot(page, "tuning-done")

    page.click("[data-action=run-compare]")
    page.wait_for_url(re.compile(r".*/compare\?runs=\d+,\d+$"), timeout=60_000)
    page.wait_for_selector("[data-ready=true]", timeout=60_000)
    tuned, thesis = (int(r) for r in page.url.split("runs=")[1].split(","))
    finished = server.read(f"/api/jobs/{job['id']}")
    assert tuned in finished["run_ids"]
    assert server.run(tuned)["gains"] == server.tuning(finished["tuning_id"])["best_gains"]
    thesis_gains = server.run(thesis)["gains"]
    assert thesis_gains["kx"] == 33.3095  # Table 5.1
    screenshot(page, "compare-tuned-vs-thesis")


def test_cancel_stops_a_running_tuning(page, server):
    spec = {**WATCHED_SPEC, "generations": 400, "seed": 12}
    job = server.submit({"kind": "tune", "spec": spec})
    page.goto(server.url(f"/jobs/{job['id']}"))
    page.wait_for_function(f"() => ({POINTS})() > 0", timeout=60_000)
    page.click("[data-action=cancel]")
    page.wait_for_selector(".job-head [data-status=cancelled]", timeout=30_000)
    assert server.wait(job["id"])["status"] == "cancelled"
    assert page.locator("[data-action=cancel]").is_hidden()
