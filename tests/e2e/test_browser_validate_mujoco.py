"""A tuning's page: "Validate in MuJoCo" starts a validate job and shows, per gain set, the objective in
wmrlab's model and in MuJoCo, their ratio, and the rank correlation."""

from __future__ import annotations

TUNE = {"controller": "bsc", "population": 4, "generations": 2, "seed": 5, "objective": "rms_epose",
        "scenario": {"robot": "turtlebot3_burger", "duration": 1.0, "control": {"rate": 30.0},
                     "trajectory": {"type": "circle", "radius": 0.5, "omega": 0.2}}}


def test_the_validate_button_fills_the_table_from_the_stored_validation(page, server, screenshot):
    tuning_id = server.tune(TUNE)["tuning_id"]
    page.goto(server.url(f"/tunings/{tuning_id}"))
    page.wait_for_selector("[data-action=validate-mujoco]:not([disabled])")
    assert page.locator("[data-table=validation]").count() == 0
    page.click("[data-action=validate-mujoco]")
    page.wait_for_selector("[data-table=validation] tbody tr", timeout=120_000)
    screenshot(page, "tuning-validate-mujoco")
    stored = server.tuning(tuning_id)["result"]["validation"]
    rows = page.locator("[data-table=validation] tbody tr")
    assert rows.count() == len(stored["sets"]) >= 2
    assert "Spearman" in page.inner_text("[data-validation=spearman]")
