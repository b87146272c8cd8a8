"""A tuning under the torque limit: its record carries the physical bound, and its page shows it beside the
gains."""

from __future__ import annotations

TUNE = {"controller": "bsc", "objective": "rms_epose", "population": 4, "generations": 1, "seed": 3,
        "scenario": {"duration": 2.0, "robot": "thesis", "trajectory": {"type": "linear"}}}


def test_the_tuning_page_shows_the_bound_and_the_ratio(page, server, screenshot):
    tuning = server.tuning(server.tune(TUNE)["tuning_id"])
    [entry] = tuning["result"]["metrics"]
    bound = entry["physical_bound"]["rms_epose"]
    assert 0.6 < bound < 0.75 and entry["physical_bound"]["torque_limit"] == 20.45  # 2 s of the chase
    page.goto(server.url(f"/tunings/{tuning['id']}"))
    line = page.wait_for_selector("[data-physical-bound]")
    screenshot(page, "tuning-physical-bound")
    ratio = entry["metrics"]["rms_epose"] / bound
    assert line.inner_text() == (f"physical bound ≥ {bound:.3f} m (no controller does better under τ_max "
                                 f"20.45 N·m); these gains are {ratio:.2f}× it")
