"""The compare view: one trace per run in every figure plus the reference, linked zoom, the metric table."""

from __future__ import annotations

import math

import pytest

from tests.e2e.scenarios import CONTROLLERS, EIGHT, LINEAR_DISTURBED

FIGURE_TRACES = """() => Object.fromEntries([...document.querySelectorAll('[data-figure]')].map(div => [
    div.dataset.figure,
    div.data.map(t => ({role: t.meta && t.meta.role, run: t.meta && t.meta.run, panel: t.meta && t.meta.panel,
                        n: t.x.length, x: t.x.slice(0, 50), y: t.y.slice(0, 50)}))]))"""


@pytest.fixture(scope="module")
def eight_runs(server):
    return server.simulate(EIGHT, CONTROLLERS)


def open_compare(page, server, runs):
    page.goto(server.url(f"/compare?runs={','.join(map(str, runs))}"))
    page.wait_for_selector("[data-ready=true]", timeout=60_000)
    return page.evaluate(FIGURE_TRACES)


def record_timing(page, artifacts_dir) -> None:
    """Write down how long the view took (the issue asks for about 1.5 s); a figure to read, not a pass mark."""
    ready, render = page.evaluate("""() => { const v = document.querySelector('[data-ready=true]');
        return [Number(v.dataset.readyAt), Number(v.dataset.renderMs)]; }""")
    line = f"compare of 3 eight runs (62.8 s each): drawn {ready:.0f} ms after navigation start, {render:.0f} ms in the view"
    (artifacts_dir / "compare-timing.txt").write_text(line + "\n")
    print(line)


def by_panel(traces, role="run"):
    panels: dict[str, list] = {}
    for t in traces:
        if t["role"] == role:
            panels.setdefault(t["panel"], []).append(t["run"])
    return panels


def test_every_figure_has_one_trace_per_run_and_the_path_one_reference(page, server, eight_runs, screenshot,
                                                                       artifacts_dir):
    figures = open_compare(page, server, eight_runs)
    record_timing(page, artifacts_dir)
    assert set(figures) == {"path", "errors", "velocities", "torques"}
    path = figures["path"]
    assert sorted(t["run"] for t in path if t["role"] == "run") == sorted(eight_runs)
    assert [t["role"] for t in path].count("reference") == 1  # the three runs share one reference
    for name, panels in (("errors", 4), ("velocities", 2), ("torques", 2)):
        runs_per_panel = by_panel(figures[name])
        assert len(runs_per_panel) == panels, name
        for panel, runs in runs_per_panel.items():
            assert sorted(runs) == sorted(eight_runs), (name, panel)
    commands = by_panel(figures["velocities"], "command")
    assert all(sorted(r) == sorted(eight_runs) for r in commands.values())
    # 62.8 s at 1 kHz is 62,833 samples; the API downsamples them for plotting.
    assert all(100 < t["n"] <= 4000 for t in path if t["role"] == "run")
    screenshot(page, "compare-eight-three-controllers")


def test_the_metric_table_marks_the_lowest_value_of_each_column(page, server, eight_runs):
    open_compare(page, server, eight_runs)
    columns = page.evaluate("""() => {
        const table = document.querySelector('[data-table=metrics]');
        const heads = [...table.querySelectorAll('thead th')].slice(1).map(th => th.textContent);
        return heads.map((head, i) => ({head, cells: [...table.querySelectorAll('tbody tr')].map(tr => ({
            run: Number(tr.dataset.run), best: tr.children[i + 1].classList.contains('best'),
            text: tr.children[i + 1].textContent}))}));
    }""")
    metrics = {rid: server.run(rid)["metrics"] for rid in eight_runs}
    head_of = {c["head"]: c for c in columns}
    epose = head_of["RMS e_pose [m]"]
    best = [c["run"] for c in epose["cells"] if c["best"]]
    assert best == [min(eight_runs, key=lambda r: metrics[r]["rms_epose"])]
    # Tables 5.11 and 5.14: on the eight from [0, 0, 0], BSC+NPID has the lowest RMS e_pose.
    npid = next(r for r in eight_runs if server.run(r)["controller"] == "bsc_npid")
    assert best == [npid]
    unranked = {"t of peak [s]", "settling [s]"}  # they describe a run's shape; no best is marked
    for column in columns:
        marked = sum(c["best"] for c in column["cells"])
        assert (marked == 0) if column["head"] in unranked else (marked >= 1), column["head"]


def test_zooming_one_time_axis_zooms_the_others(page, server, eight_runs):
    open_compare(page, server, eight_runs)
    page.evaluate("() => Plotly.relayout(document.querySelector('[data-figure=errors]'), {'xaxis.range': [10, 20]})")
    page.wait_for_function("""() => ['velocities', 'torques'].every(name => {
        const r = document.querySelector(`[data-figure=${name}]`).layout.xaxis.range;
        return r && Math.abs(r[0] - 10) < 1e-9 && Math.abs(r[1] - 20) < 1e-9; })""", timeout=5_000)
    path_range = page.evaluate("() => document.querySelector('[data-figure=path]').layout.xaxis.range")
    assert path_range is None or path_range != [10, 20]  # the x–y plot is in metres, not seconds
    # Each panel's y axis fits what is in view: e_y of the three runs over 10 s ≤ t ≤ 20 s at full resolution,
    # with 5 % padding (the plotted series keep every bucket's extrema, so only the window's edges may differ).
    in_view = []
    for run in eight_runs:
        series = server.http.get(f"/api/runs/{run}/timeseries", params={"channels": "e_y", "full": "true"}).json()
        in_view += [y for t, y in zip(series["t"], series["e_y"]) if 10 <= t <= 20]
    lo, hi = min(in_view), max(in_view)
    pad = 0.05 * (hi - lo)
    y_range = page.evaluate("() => document.querySelector('[data-figure=errors]').layout.yaxis2.range")
    assert y_range == pytest.approx([lo - pad, hi + pad], abs=0.02 * (hi - lo))
    full_range = page.evaluate("() => { const d = document.querySelector('[data-figure=errors]');"
                               " return [Math.min(...d.data.filter(t => t.yaxis === 'y2').flatMap(t => t.y)),"
                               " Math.max(...d.data.filter(t => t.yaxis === 'y2').flatMap(t => t.y))]; }")
    assert full_range[1] - full_range[0] > 2 * (hi - lo)  # the start transient is out of view and out of range


def test_the_disturbance_is_drawn_from_the_scenario(page, server, screenshot):
    runs = server.simulate(LINEAR_DISTURBED, ["bsc", "bsc_npid"])
    figures = open_compare(page, server, runs)
    disturbance = [t for t in figures["torques"] if t["role"] == "disturbance"]
    assert len(disturbance) == 2  # one per torque panel, shared by both runs
    for t in disturbance:
        for tk, yk in zip(t["x"], t["y"]):
            assert yk == pytest.approx(4.0 * math.sin(2.0 * tk), abs=1e-9)  # section 5.2.3: A sin(f t)
    screenshot(page, "compare-linear-disturbed")
