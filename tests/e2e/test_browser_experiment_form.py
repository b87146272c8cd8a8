"""The new-experiment form: a submitted scenario becomes stored runs; the API's messages sit by their fields."""

from __future__ import annotations

import re
import uuid


def fill(page, field: str, value: str) -> None:
    page.fill(f"[data-field='{field}'] input", value)


def test_a_scenario_submitted_from_the_form_appears_as_a_run(page, server, screenshot):
    name = f"form circle {uuid.uuid4().hex[:8]}"
    page.goto(server.url("/new"))
    page.wait_for_selector("form.experiment-form")
    page.get_by_role("button", name="only BSC+NPID", exact=True).click()
    fill(page, "name", name)
    page.select_option("select[name='trajectory.type']", "circle")
    fill(page, "trajectory.radius", "3")
    fill(page, "trajectory.omega", "0.4")
    fill(page, "duration", "4")
    fill(page, "initial_pose.2", "pi/2")
    fill(page, "disturbance.amplitude", "2")
    screenshot(page, "new-experiment-filled")
    job_id, run = server.submit_from(page)
    screenshot(page, "job-simulate-done")
    run_id = run["id"]
    assert run["controller"] == "bsc_npid" and run["job_id"] == job_id
    scenario = run["scenario"]
    assert scenario["trajectory"] == {"type": "circle", "radius": 3.0, "omega": 0.4}
    assert scenario["duration"] == 4.0 and scenario["disturbance"]["amplitude"] == 2.0
    assert abs(scenario["initial_pose"][2] - 3.141592653589793 / 2) < 1e-12

    page.goto(server.url(f"/runs?job={job_id}"))
    row = page.locator(f"tr[data-run='{run_id}']")
    row.wait_for()
    assert name in row.inner_text()


def test_validation_messages_appear_next_to_their_fields(page, server, screenshot):
    jobs_before = server.http.get("/api/jobs").json()["total"]
    page.goto(server.url("/new"))
    page.wait_for_selector("form.experiment-form")
    page.get_by_role("button", name="only BSC", exact=True).click()
    fill(page, "dt", "0.5")  # ScenarioSpec: dt <= 0.1
    page.click("button[data-action=submit]")
    dt_error = page.locator("[data-field='dt'] .field-error")
    dt_error.wait_for()
    assert "0.1" in dt_error.inner_text() and "0.5" in dt_error.inner_text()
    screenshot(page, "new-experiment-validation-dt")

    fill(page, "dt", "0.001")
    kx = ".gains-table[data-controller=bsc] [data-field='gains.kx']"
    page.fill(f"{kx} input", "-3")  # gains must lie in [0, 1e5]
    page.click("button[data-action=submit]")
    kx_error = page.locator(f"{kx} .field-error")
    kx_error.wait_for()
    assert "0 <= gain" in kx_error.inner_text() and "-3" in kx_error.inner_text()
    assert page.locator("[data-field='dt'] .field-error").count() == 0  # cleared once dt was fixed
    assert re.search(r"/new$", page.url)  # nothing was submitted
    assert server.http.get("/api/jobs").json()["total"] == jobs_before
    screenshot(page, "new-experiment-validation-gain")


def test_a_preset_fills_the_form(page, server):
    page.goto(server.url("/new"))
    page.click("[data-paths~='thesis/eight-p1_2_90-bsc.toml']")
    assert page.input_value("select[name='trajectory.type']") == "eight"
    assert page.input_value("[data-field='initial_pose.0'] input") == "1"
    assert page.input_value("[data-field='initial_pose.1'] input") == "2"
    assert float(page.input_value("[data-field='duration'] input")) > 62.8
    checked = page.eval_on_selector_all("input[name=controllers]:checked", "boxes => boxes.map(b => b.value)")
    registered = [c["name"] for c in server.http.get("/api/controllers").json()]
    assert sorted(checked) == sorted(registered)  # a scenario preset leaves the controllers as chosen (all)
