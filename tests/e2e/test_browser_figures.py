"""Figures for papers from the compare and tuning views: exports of the chosen format and size, the view's time
window carried along, and no Plotly Cloud button anywhere."""

from __future__ import annotations

import struct
import xml.etree.ElementTree as ET

import pytest

from tests.e2e.scenarios import SHORT_LINEAR

MODEBAR_TITLES = "() => [...document.querySelectorAll('.modebar-btn')].map(b => b.getAttribute('data-title'))"


@pytest.fixture(scope="module")
def short_runs(server):
    return server.simulate({**SHORT_LINEAR, "name": "figures"}, ["bsc", "bsc_npid"])


def open_compare(page, server, runs):
    page.goto(server.url(f"/compare?runs={','.join(map(str, runs))}"))
    page.wait_for_selector("[data-ready=true]", timeout=60_000)


def download(page, form_values: dict) -> tuple[str, bytes]:
    form = page.locator("[data-export=figure]")
    for name, value in form_values.items():
        form.locator(f"select[name={name}]").select_option(value)
    with page.expect_download(timeout=120_000) as info:
        form.locator("[data-action=export-figure]").click()
    d = info.value
    return d.url, open(d.path(), "rb").read()


def test_a_figure_exports_as_svg_and_png_of_the_chosen_width_with_the_time_window(page, server, short_runs,
                                                                                   screenshot):
    open_compare(page, server, short_runs)
    titles = page.evaluate(MODEBAR_TITLES)
    assert titles and "Download plot as a PNG" in titles
    assert not [t for t in titles if "Share" in t or "Chart Studio" in t or "Edit" in t]
    page.click("[data-action=after-start]")  # from t = 0.2 s for a 2 s run (also the default window)
    page.wait_for_function("() => document.querySelector('[data-export-window]').textContent.includes('0.2 s')")
    url, svg = download(page, {"kind": "errors", "format": "svg", "width": "single"})
    assert "t0=0.2" in url and "width=single" in url
    root = ET.fromstring(svg)
    assert root.get("width") == "336"  # 88.9 mm at 96 px per inch
    assert "0.2 s ≤ t ≤ 2 s" in svg.decode()  # the title names the window
    url, png = download(page, {"kind": "path", "format": "png", "width": "double"})
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    width, _ = struct.unpack(">II", png[16:24])
    assert abs(width - 687 * 300 / 96) <= 1  # 181.9 mm at 300 dpi
    screenshot(page, "compare-figure-export")


def test_the_tuning_view_draws_and_exports_its_convergence(page, server):
    job = server.tune({"controller": "bsc", "population": 4, "generations": 2, "seed": 3,
                       "scenario": {"duration": 1.0, "trajectory": {"type": "linear"}}})
    page.goto(server.url(f"/tunings/{job['tuning_id']}"))
    page.wait_for_function("() => document.querySelector('[data-figure=convergence]')?.data?.length === 2")
    assert not [t for t in page.evaluate(MODEBAR_TITLES) if "Share" in t or "Chart Studio" in t]
    _, pdf = download(page, {"format": "pdf", "width": "single"})
    assert pdf.startswith(b"%PDF-")


def test_the_default_window_starts_after_the_transient_visibly_and_reversibly(page, server, short_runs):
    open_compare(page, server, short_runs)
    ranges = page.evaluate("() => ['errors', 'velocities', 'torques'].map(n => document.querySelector(`[data-figure=${n}]`).layout.xaxis.range)")
    assert all(r == [0.2, 2.0] for r in ranges)  # 2 s runs: from t = 0.2 s
    assert page.get_attribute("[data-action=after-start]", "aria-pressed") == "true"
    page.click("[data-action=whole-run]")
    page.wait_for_function("() => document.querySelector('[data-action=whole-run]').getAttribute('aria-pressed') === 'true'")
    start = page.evaluate("() => document.querySelector('[data-figure=errors]').layout.xaxis.range[0]")
    assert start < 0.01
    assert page.get_attribute("[data-action=after-start]", "aria-pressed") == "false"
