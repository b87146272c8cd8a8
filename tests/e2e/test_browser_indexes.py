"""The index pages of jobs, tunings and campaigns, in Chromium: each lists what is stored with its state, kind
and links, is reached from the navigation (aria-current), and deletes after saying what it keeps or removes."""

from __future__ import annotations

CURRENT = "() => [...document.querySelectorAll('.mainnav a[aria-current=page]')].map(a => a.dataset.section)"
TUNE = {"controller": "bsc_pid", "population": 4, "generations": 2, "seed": 11,
        "scenario": {"duration": 0.5, "trajectory": {"type": "linear"}}}
CAMPAIGN = {"name": "index campaign", "base": {"duration": 0.4}, "seed": 2,
            "vary": {"disturbance": {"amplitude": {"linspace": [0, 2, 2]}}}}


def confirm(page, expect_in_summary: str) -> str:
    dialog = page.locator("dialog.deletion-dialog")
    summary = dialog.locator("[data-role=summary]")
    summary.wait_for()
    page.wait_for_function("t => document.querySelector('dialog.deletion-dialog [data-role=summary]')"
                           "?.textContent.includes(t)", arg=expect_in_summary)
    text = summary.inner_text()
    dialog.locator("[data-action=confirm-delete]:not([disabled])").click()
    return text


def test_the_jobs_index_lists_and_deletes_a_job_keeping_its_runs(page, server, screenshot):
    runs = server.simulate({"name": "jobs index", "duration": 0.3, "trajectory": {"type": "linear"}},
                           ["bsc", "bsc_pid"], force=True)
    job = server.run(runs[0])["job_id"]
    page.goto(server.url("/runs"))
    page.click(".mainnav a[data-section=jobs]")
    page.wait_for_selector(f"[data-table=jobs] tr[data-job='{job}']")
    assert page.evaluate(CURRENT) == ["jobs"]
    row = page.locator(f"[data-table=jobs] tr[data-job='{job}']")
    assert "simulate" in row.inner_text() and "succeeded" in row.inner_text() and "2 runs" in row.inner_text()
    screenshot(page, "index-jobs", full_page=False)
    row.locator("[data-action=delete]").click()
    text = confirm(page, "Keeps 2 runs")
    assert text.startswith(f"Deletes job {job}: 1 job,")
    page.wait_for_function(f"() => !document.querySelector(\"[data-table=jobs] tr[data-job='{job}']\")")
    assert server.http.get(f"/api/jobs/{job}").status_code == 404
    assert all(server.http.get(f"/api/runs/{r}").json()["job_id"] is None for r in runs)


def test_the_tunings_index_deletes_a_tuning_with_its_runs_when_asked(page, server):
    job = server.tune(TUNE)
    tuning = job["tuning_id"]
    tuned_runs = server.read("/api/runs", tuning=tuning)["items"]
    page.goto(server.url("/tunings"))
    row = page.locator(f"[data-table=tunings] tr[data-tuning='{tuning}']")
    row.wait_for()
    assert page.evaluate(CURRENT) == ["tunings"]
    assert "BSC+PID" in row.inner_text() and "succeeded" in row.inner_text()
    row.locator(f"a[href='/runs?tuning={tuning}']").click()  # its runs, in the runs table
    page.wait_for_selector("[data-table=runs] tbody tr[data-run]")
    shown = page.eval_on_selector_all("[data-table=runs] tbody tr[data-run]", "rows => rows.map(r => Number(r.dataset.run))")
    assert sorted(shown) == sorted(r["id"] for r in tuned_runs) and f"tuning {tuning}" in page.inner_text("main .notice-info")
    page.go_back()
    row.wait_for()
    row.locator("[data-action=delete]").click()
    page.locator("dialog.deletion-dialog [data-role=summary]").wait_for()
    assert "Keeps 1 job" in page.inner_text("dialog.deletion-dialog [data-role=summary]")
    page.check("dialog.deletion-dialog input[name=with_runs]")
    page.wait_for_selector("dialog.deletion-dialog [data-side=removes] li[data-part=runs]")
    confirm(page, f"{len(tuned_runs)} run")
    page.wait_for_function(f"() => !document.querySelector(\"[data-table=tunings] tr[data-tuning='{tuning}']\")")
    assert server.http.get(f"/api/tunings/{tuning}").status_code == 404
    assert all(server.http.get(f"/api/runs/{r['id']}").status_code == 404 for r in tuned_runs)
    assert server.http.get(f"/api/jobs/{job['id']}").status_code == 200  # the job that ran it is kept
    page.goto(server.url(f"/jobs/{job['id']}"))
    page.wait_for_selector("main .notice-warn")
    assert f"tuning {tuning} was deleted" in page.inner_text("main .notice-warn")


def test_the_jobs_index_pages_newest_first(page, server):
    total = server.http.get("/api/jobs", params={"limit": 1}).json()["total"]
    for i in range(max(0, 26 - total)):  # more than one page of 25
        server.submit({"kind": "simulate", "scenario": {"controller": "bsc", "duration": 0.05 + 0.01 * i,
                                                         "trajectory": {"type": "linear"}}})
    newest = server.http.get("/api/jobs", params={"limit": 50}).json()["items"]
    page.goto(server.url("/jobs"))
    page.wait_for_selector("[data-table=jobs] tr[data-job]")
    shown = page.eval_on_selector_all("[data-table=jobs] tr[data-job]", "rows => rows.map(r => Number(r.dataset.job))")
    assert shown == [j["id"] for j in newest[:25]]
    page.click("[data-role=pager] a:has-text('older')")
    page.wait_for_url("**/jobs?offset=25")
    page.wait_for_selector(f"[data-table=jobs] tr[data-job='{newest[25]['id']}']")  # the older page is drawn
    older = page.eval_on_selector_all("[data-table=jobs] tr[data-job]", "rows => rows.map(r => Number(r.dataset.job))")
    assert older and older[0] == newest[25]["id"] and not set(older) & set(shown)


def test_the_campaigns_index_deletes_a_campaign_and_its_job(page, server):
    submitted = server.submit_campaign(CAMPAIGN)
    campaign, job = submitted["campaign_id"], submitted["job"]["id"]
    server.succeeded(job)
    page.goto(server.url("/campaigns"))
    row = page.locator(f"[data-table=campaigns] tr[data-campaign='{campaign}']")
    row.wait_for()
    row.locator("[data-action=delete]").click()
    text = confirm(page, "campaign samples")
    assert text.startswith(f"Deletes campaign {campaign}: 1 campaign,") and "1 job" in text
    page.wait_for_function(f"() => !document.querySelector(\"[data-table=campaigns] tr[data-campaign='{campaign}']\")")
    assert server.http.get(f"/api/campaigns/{campaign}").status_code == 404
    assert server.http.get(f"/api/jobs/{job}").status_code == 404
