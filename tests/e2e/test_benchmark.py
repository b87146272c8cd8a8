"""The benchmark view: the leaderboard of a finished benchmark (medians as the API reports them, significant
wins marked where its tests say so), the optimizers' ranks, anytime curves per controller and scenario kept in
the address, the Pareto fronts, downloads, a cell opened as its best run in the compare view — and no inline script or handler."""

from __future__ import annotations

import pytest

SPEC = {"name": "browser benchmark", "controllers": ["bsc", "bsc_npid"], "scenarios": ["linear-origin", "circle"],
        "optimizers": ["de", "random", "ga"], "budget": 20, "population": 10, "seeds": 3, "pareto": "control_energy"}


@pytest.fixture(scope="module")
def benchmark(server):
    response = server.http.post("/api/benchmarks", json={"spec": SPEC})
    assert response.status_code == 202, response.text
    body = response.json()
    server.succeeded(body["job"]["id"], timeout=240)
    return server.read(f"/api/benchmarks/{body['benchmark_id']}")


def test_the_leaderboard_shows_the_reported_medians_and_marks_significant_wins(page, server, benchmark, screenshot):
    page.goto(server.url(f"/benchmarks/{benchmark['id']}?optimizer=de"))
    page.wait_for_selector("[data-results=ready]")
    assert page.inner_text("main h1").startswith(f"Benchmark {benchmark['id']}: browser benchmark")
    report = benchmark["report"]
    for scenario in SPEC["scenarios"]:
        for controller in SPEC["controllers"]:
            cell = page.locator(f"[data-table=leaderboard] tr[data-scenario='{scenario}'] td[data-controller={controller}]")
            summary = next(s for s in report["summaries"] if (s["scenario"], s["controller"], s["optimizer"]) ==
                           (scenario, controller, "de"))
            assert float(cell.locator("[data-action=open-best-run]").inner_text()) == pytest.approx(summary["median"], rel=2e-3)  # 4 significant digits
            tests = next(t for t in report["controller_tests"] if t["scenario"] == scenario)
            wins = any(p["significant"] and p["better"] == controller for p in tests["pairs"])
            assert cell.get_attribute("data-significant") == ("yes" if wins else "no")
    assert page.locator("[data-table=optimizers] tbody tr").count() == 3
    traces = page.evaluate("() => document.querySelector('[data-figure=anytime]').data.length")
    assert traces == 3 * 3  # a line and its band's two edges per optimizer
    fronts = page.evaluate("() => document.querySelector('[data-figure=pareto]').data.map(t => [t.name, t.x.length])")
    expected = [f for f in report["pareto"] if f["scenario"] == "linear-origin"]
    assert [n for n, _ in fronts] == ["BSC", "BSC+NPID"] and [k for _, k in fronts] == [len(f["front"]) for f in expected]
    screenshot(page, "benchmark")


def test_the_choices_are_kept_in_the_address_and_downloads_are_served(page, server, benchmark):
    page.goto(server.url(f"/benchmarks/{benchmark['id']}"))
    page.wait_for_selector("[data-results=ready]")
    page.select_option("[data-control=scenario]", "circle")
    # the figure is fetched from the API and drawn again: no layout until it arrives
    page.wait_for_function("() => document.querySelector('[data-figure=anytime]').layout?.title.text.includes('circle')")
    assert "scenario=circle" in page.url
    href = page.get_attribute("[data-download=leaderboard-csv]", "href")
    assert server.http.get(href).text.startswith("scenario,controller,optimizer")


def test_a_cell_opens_its_best_run_in_the_compare_view(page, server, benchmark):
    page.goto(server.url(f"/benchmarks/{benchmark['id']}?optimizer=best"))
    page.wait_for_selector("[data-results=ready]")
    page.click("[data-table=leaderboard] tr[data-scenario=linear-origin] td[data-controller=bsc_npid] [data-action=open-best-run]")
    page.wait_for_url("**/compare?runs=*", timeout=60_000)
    page.wait_for_selector("[data-table=compare-metrics], table", timeout=60_000)


def test_the_page_has_no_inline_script_or_handler(page, server, benchmark):
    page.goto(server.url(f"/benchmarks/{benchmark['id']}"))
    page.wait_for_selector("[data-results=ready]")
    inline = page.evaluate("""() => [...document.querySelectorAll('*')].flatMap(el =>
        [...el.attributes].filter(a => a.name.startsWith('on')).map(a => el.tagName + ' ' + a.name))
        .concat([...document.scripts].filter(s => !s.src).map(() => 'inline script'))""")
    assert inline == []


def test_an_nsga2_tuning_shows_its_stored_pareto_front(page, server):
    spec = {"controller": "bsc", "population": 12, "budget": 96, "seed": 3,
            "optimizer": {"type": "nsga2", "against": "control_energy"},
            "scenario": {"duration": 2.0, "trajectory": {"type": "linear"}}}
    tuning = server.tuning(server.tune(spec)["tuning_id"])
    front = tuning["result"]["front"]
    page.goto(server.url(f"/tunings/{tuning['id']}"))
    page.wait_for_selector("[data-figure=pareto] .main-svg")
    x = page.evaluate("() => document.querySelector('[data-figure=pareto]').data[0].x")
    assert x == pytest.approx([p["itae"] for p in front]) and len(x) >= 2
