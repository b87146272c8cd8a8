"""The identifications page at 390 px (a phone): a CSV log of known truth uploaded through its form (the
format taken from the file's extension) is identified, stored and opened, with its estimates, held-out
prediction and residual plot, and listed on the index; the page does not scroll sideways."""

from __future__ import annotations

import re

import pytest

import wmrlab
from tests.e2e.test_browser_narrow_and_realism_columns import PHONE
from tests.logs.bags import run_channels, write_csv

PLANT = {"mass": 132.0, "inertia": 18.08, "wheel_friction": [0.05, 0.01]}


def test_a_log_uploaded_on_a_phone_is_identified_and_stored(page, server, tmp_path, screenshot):
    run = wmrlab.simulate({"controller": "bsc", "gains": {"k1": 5.0, "k2": 5.0},
                           "trajectory": {"type": "eight"}, "duration": 20.0, "plant": PLANT})
    log = write_csv(tmp_path / "robot run.csv", run_channels(run, every=10))
    page.set_viewport_size(PHONE)
    page.goto(server.url("/identifications"))
    current = ("() => [...document.querySelectorAll('.mainnav a[aria-current=page]')]"
               ".map(a => a.dataset.section)")
    assert page.evaluate(current) == ["identifications"]
    page.set_input_files("input[name=log]", str(log))
    assert page.input_value("select[name=format]") == "csv"
    page.fill("input[name=name]", "phone upload")
    page.click("[data-action=identify]")
    page.wait_for_url(re.compile(r".*/identifications/\d+$"))
    page.wait_for_selector("[data-figure=residuals] .main-svg")
    mass = page.inner_text("[data-table=estimates] tr[data-estimate=effective_mass] td.num")
    assert float(mass) == pytest.approx(132.0, rel=0.03)
    held = page.locator("[data-table=heldout] tr[data-row=identified] td.num").all_inner_texts()
    base = page.locator("[data-table=heldout] tr[data-row=base] td.num").all_inner_texts()
    assert float(held[0]) < float(base[0])  # RMS v: the identified robot predicts the held-out end better
    # a log without motor currents has no motors' section, and nothing stands in its place
    assert "null" not in page.inner_text("main").split()
    assert page.evaluate("() => document.documentElement.scrollWidth") <= PHONE["width"]
    screenshot(page, "identification-390px", full_page=False)
    ident = page.url.rsplit("/", 1)[1]
    page.goto(server.url("/identifications"))
    row = page.locator(f"[data-table=identifications] tr[data-identification='{ident}']")
    assert "phone upload" in row.inner_text() and "robot run.csv" in row.inner_text()
    assert page.evaluate("() => document.documentElement.scrollWidth") <= PHONE["width"]
