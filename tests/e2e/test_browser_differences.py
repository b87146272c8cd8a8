"""The compare view's "what differs" table: exactly the differing fields; legends and headers made of them."""

from __future__ import annotations

LINEAR = {"duration": 1.5, "trajectory": {"type": "linear"}}


def test_the_differences_table_lists_exactly_the_differing_fields(page, server, screenshot):
    base = server.simulate({**LINEAR, "name": "nominal"}, ["bsc"])[0]
    heavy = server.simulate({**LINEAR, "name": "heavier plant", "plant": {"mass": 132.0}}, ["bsc"])[0]
    limited = server.simulate({**LINEAR, "name": "limited", "robot": {"torque_limit": 20.45}}, ["bsc"])[0]
    page.goto(server.url(f"/compare?runs={base},{heavy},{limited}"))
    page.wait_for_selector("[data-ready=true]", timeout=60_000)
    fields = page.eval_on_selector_all("[data-table=differences] tbody tr", "rows => rows.map(r => r.dataset.field)")
    assert sorted(fields) == ["plant.mass", "robot.torque_limit"]
    cell = page.locator(f"[data-table=differences] tr[data-field='plant.mass'] td[data-run='{heavy}']").inner_text()
    assert cell == "132 kg"
    legend = page.evaluate("""() => document.querySelector('[data-figure=errors]').data
        .filter(t => t.showlegend !== false && t.meta.role === 'run').map(t => t.name)""")
    assert any("τ_max 20.45 N·m" in name for name in legend)
    assert any("plant mass 132 kg" in name for name in legend)
    header = page.locator(f".chip[data-run='{limited}'] .chip-label").inner_text()
    assert "τ_max 20.45 N·m" in header
    assert page.locator("[data-run-bound]").evaluate_all("ps => ps.map(p => p.dataset.runBound)") == [str(limited)]
    screenshot(page, "compare-differences")


def test_runs_that_share_everything_say_so(page, server):
    runs = server.simulate({**LINEAR, "name": "same"}, ["bsc", "bsc_npid"])
    page.goto(server.url(f"/compare?runs={runs[0]},{runs[1]}"))
    page.wait_for_selector("[data-ready=true]", timeout=60_000)
    fields = page.eval_on_selector_all("[data-table=differences] tbody tr", "rows => rows.map(r => r.dataset.field)")
    assert fields == ["controller"]


def test_tables_and_series_download_from_the_compare_and_job_pages(page, server):
    runs = server.simulate({**LINEAR, "name": "downloads"}, ["bsc", "bsc_npid"])
    page.goto(server.url(f"/compare?runs={runs[0]},{runs[1]}"))
    page.wait_for_selector("[data-ready=true]", timeout=60_000)
    with page.expect_download() as info:
        page.click("[data-download=table-csv]")
    text = open(info.value.path(), encoding="utf-8").read()
    lines = text.splitlines()
    assert lines[0].startswith("Run,e_x (m)") and "final e_pose (m)" in lines[0]
    # Two runs (named as stored) and the reduction, quoted when a name holds a comma ("BSC, downloads").
    assert len(lines) == 4 and lines[3].lstrip('"').startswith("reduced by %")
    with page.expect_download() as info:
        page.click("[data-download=table-latex]")
    assert "\\begin{tabular}" in open(info.value.path(), encoding="utf-8").read()
    with page.expect_download() as info:
        page.click(f"[data-download=series-mat-{runs[0]}]")
    assert open(info.value.path(), "rb").read(116).startswith(b"MATLAB 5.0 MAT-file")
    with page.expect_download() as info:
        page.click(f"[data-download=series-csv-{runs[1]}]")
    assert open(info.value.path(), encoding="utf-8").readline().startswith("t,")
    job = server.run(runs[0])["job_id"]
    server.open_job(page, job)
    with page.expect_download() as info:
        page.click("[data-download=table-markdown]")
    assert "| Run |" in open(info.value.path(), encoding="utf-8").read()
