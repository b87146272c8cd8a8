"""/new with presets independent of the controllers and runs named per controller; a tuning and the run it
produced linked both ways; the thesis page's downloads; the compare view's group mean ± band."""

from __future__ import annotations

import csv
import io
import re

import pytest

from tests.e2e.scenarios import SHORT_LINEAR

PRESET = "thesis/eight-p1_2_90-bsc.toml"
TRACES = "name => document.querySelector(`[data-figure=${name}]`).data.map(t => ({name: t.name, role: t.meta && t.meta.role, panel: t.meta && t.meta.panel, members: t.meta && t.meta.members, x: t.x, y: t.y}))"


def _labels(server) -> dict[str, str]:
    return {c["name"]: c["label"] for c in server.http.get("/api/controllers").json()}


def test_a_scenario_preset_keeps_the_controllers_chosen_and_names_each_run_for_its_own(page, server, screenshot):
    labels = _labels(server)
    page.goto(server.url("/new"))
    page.wait_for_selector("form.experiment-form")
    page.get_by_role("button", name="only BSC+NPID", exact=True).click()
    page.check("input[name=controllers][value=sliding_mode]")
    # The scenario is listed once, whichever controllers' files hold it.
    entry = page.locator(f"button[data-paths~='{PRESET}']")
    assert entry.inner_text() == "eight, [1, 2, π/2]"
    assert page.get_by_role("button", name="eight, [1, 2, π/2]", exact=True).count() == 1
    assert "baselines/eight-p1_2_90-sliding_mode.toml" in entry.get_attribute("data-paths").split()
    entry.click()
    chosen = page.eval_on_selector_all("input[name=controllers]:checked", "boxes => boxes.map(b => b.value)")
    assert sorted(chosen) == ["bsc_npid", "sliding_mode"]  # the preset is BSC's, the choice stays
    assert page.input_value("[data-field='name'] input") == "eight, [1, 2, π/2]"
    page.fill("[data-field='duration'] input", "3")
    screenshot(page, "new-preset-independent")
    page.click("button[data-action=submit]")
    page.wait_for_url(re.compile(r".*/jobs/\d+$"))
    runs = server.runs_of(server.succeeded(int(page.url.rsplit("/", 1)[1])))
    assert sorted(r["controller"] for r in runs) == ["bsc_npid", "sliding_mode"]
    for run in runs:
        assert run["name"] == f"{labels[run['controller']]}, eight, [1, 2, π/2]"
        assert not run["name"].startswith(f"{labels['bsc']},")


def test_a_tuning_job_links_the_run_it_produced_and_the_run_its_tuning(page, server, screenshot):
    job = server.tune({"controller": "bsc", "population": 6, "generations": 2, "seed": 5,
                       "scenario": {**SHORT_LINEAR, "duration": 1.0}})
    (run_id,) = job["run_ids"]
    page.goto(server.url(f"/jobs/{job['id']}"))
    tuned = page.locator(f"[data-tuned-run='{run_id}'] a")
    tuned.wait_for(timeout=60_000)
    assert tuned.get_attribute("href") == f"/compare?runs={run_id}"
    screenshot(page, "tuning-job-produced-run")

    page.goto(server.url(f"/tunings/{job['tuning_id']}"))
    produced = page.locator("[data-produced=runs] a")
    produced.first.wait_for()
    assert produced.get_attribute("href") == f"/compare?runs={run_id}"

    page.goto(server.url(f"/compare?runs={run_id}"))
    back = page.locator(f".chip[data-run='{run_id}'] [data-run-tuning] a")
    back.wait_for()
    assert back.get_attribute("href") == f"/tunings/{job['tuning_id']}"


@pytest.mark.parametrize("fmt", ["csv", "latex", "markdown"])
def test_the_thesis_tables_download_from_the_thesis_page(page, server, fmt):
    page.goto(server.url("/thesis"))
    page.wait_for_selector("[data-ready=true]", timeout=120_000)
    link = page.locator(f"a[data-download=thesis-{fmt}]")
    with page.expect_download() as caught:
        link.click()
    download = caught.value
    content = open(download.path(), "rb").read()
    assert content == server.http.get("/api/thesis/export", params={"format": fmt}).content
    assert download.suggested_filename == f"wmrlab-thesis-tables.{ {'csv': 'csv', 'latex': 'tex', 'markdown': 'md'}[fmt] }"
    if fmt == "csv":  # every reproduced row's RMS e_pose is in it, at the export's 4 decimals
        cells = {cell for row in csv.reader(io.StringIO(content.decode("utf-8"))) for cell in row}
        for row in server.http.get("/api/thesis").json()["rows"]:
            assert f"{row['rms_epose']:.4f}" in cells


@pytest.fixture(scope="module")
def many_runs(server):
    """BSC and BSC+NPID from three initial poses on one reference: six runs, two groups by controller."""
    ids = []
    for pose in ([0.0, 0.0, 0.0], [0.4, -0.2, 0.1], [-0.3, 0.5, 0.0]):
        ids += server.simulate({**SHORT_LINEAR, "initial_pose": pose}, ["bsc", "bsc_npid"])
    return ids


def test_many_runs_draw_as_group_mean_and_band_on_request(page, server, many_runs, screenshot):
    page.goto(server.url(f"/compare?runs={','.join(map(str, many_runs))}"))
    page.wait_for_selector("[data-ready=true]", timeout=60_000)
    assert page.get_attribute("[data-group=none]", "aria-pressed") == "true"
    page.click("[data-group=controller]")
    page.wait_for_selector(".figures[data-grouping=controller]")
    traces = page.evaluate(TRACES, "errors")
    means = [t for t in traces if t["role"] == "run" and t["panel"] == "e_x [m]"]
    assert len(means) == 2 and all("mean ± σ of 3 runs" in t["name"] for t in means)
    bands = [t for t in traces if t["role"] == "band" and t["panel"] == "e_x [m]"]
    assert len(bands) == 4 and sorted(sorted(b["members"]) for b in bands[::2]) == sorted(
        sorted(r for r in many_runs if server.run(r)["controller"] == c) for c in ("bsc", "bsc_npid"))
    served = server.http.get("/api/figures", params={"runs": ",".join(map(str, many_runs)), "kinds": "errors",
                                                     "group": "controller", "max_points": 3000}).json()
    assert [t["y"] for t in served["figures"]["errors"]["data"]] == [t["y"] for t in traces]  # as defined server-side
    path = page.evaluate(TRACES, "path")
    assert len([t for t in path if t["role"] == "run"]) == 6  # the paths stay per run
    assert "group=controller" in page.evaluate("() => { const a = document.querySelector('[data-action=export-figure]');"
                                               " a.dispatchEvent(new Event('focus')); return a.href; }")
    assert "group=controller" in page.url
    screenshot(page, "compare-group-bands")
    page.click("[data-group=none]")
    page.wait_for_selector(".figures[data-grouping=none]")
    assert len([t for t in page.evaluate(TRACES, "errors") if t["role"] == "run" and t["panel"] == "e_x [m]"]) == 6


def test_tuning_several_controllers_from_new_names_each_tuned_run_for_its_own(page, server):
    labels = _labels(server)
    page.goto(server.url("/new"))
    page.wait_for_selector("form.experiment-form")
    page.get_by_role("button", name="only BSC", exact=True).click()
    page.check("input[name=controllers][value=bsc_pid]")
    page.fill("[data-field='name'] input", "short tune")
    # A horizon and seed no other test uses: an identical tuned run stored earlier would be reused, with its name.
    page.fill("[data-field='duration'] input", "1.3")
    page.check("input[name=tune]")
    page.fill("[data-field='population'] input", "4")
    page.fill("[data-field='generations'] input", "1")
    page.fill("[data-field='seed'] input", "29")
    page.click("button[data-action=submit]")
    page.wait_for_url(re.compile(r".*/jobs/\d+\?group=\d+,\d+$"))
    ids = [int(i) for i in page.url.split("group=")[1].split(",")]
    for job_id in ids:
        job = server.succeeded(job_id)
        (run,) = server.runs_of(job)
        assert run["name"] == f"{labels[run['controller']]}, short tune" and run["tuning_id"] == job["tuning_id"]
