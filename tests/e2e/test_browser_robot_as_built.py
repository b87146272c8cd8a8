"""/new with the robot as built: a 30-Hz TurtleBot3 Burger run started from the form, the API's dt message by
its field first, then the run's layers in its job's header. Before a preset is chosen, the blank fields show the
service's defaults as GET /api/defaults gives them."""

from __future__ import annotations

import json

from wmrlab.core.control_rate import step_for
from wmrlab.scenario import robots

BURGER = robots.get("turtlebot3_burger")


def fill(page, field: str, value: str) -> None:
    page.fill(f"[data-field='{field}'] input", value)


def placeholder(page, field: str) -> str | None:
    return page.get_attribute(f"[data-field='{field}'] input", "placeholder")


def served_defaults_with_figures_of_its_own(server, page) -> dict:
    """/api/defaults as the service gives it, with a few figures changed on the way to the page: what the form
    then shows can only have come from the answer."""
    defaults = server.read("/api/defaults")
    defaults["scenario"]["robot"].update(mass=99.5, friction_smoothing=0.02)
    defaults["scenario"]["duration"] = 12.5
    defaults["scenario"]["actuator"]["resistance"] = 6.5
    defaults["tuning"]["population"] = 17
    page.route("**/api/defaults", lambda route: route.fulfill(status=200, content_type="application/json",
                                                               body=json.dumps(defaults)))
    return defaults


def test_a_30_hz_turtlebot3_run_from_the_form(page, server, screenshot):
    defaults = served_defaults_with_figures_of_its_own(server, page)
    page.goto(server.url("/new"))
    page.wait_for_selector("form.experiment-form")
    shown = {field: placeholder(page, field) for field in ("robot.mass", "robot.inertia", "robot.torque_limit",
                                                            "robot.friction_smoothing", "robot.wheel_friction.0",
                                                            "duration", "dt", "actuator.resistance", "population")}
    robot = defaults["scenario"]["robot"]
    assert shown == {"robot.mass": "99.5", "robot.inertia": f"{robot['inertia']:g}", "robot.torque_limit": "off",
                     "robot.friction_smoothing": "0.02", "robot.wheel_friction.0": "0", "duration": "12.5",
                     "dt": f"{defaults['scenario']['dt']:g}", "actuator.resistance": "6.5", "population": "17"}
    page.get_by_role("button", name="only BSC+NPID", exact=True).click()
    page.select_option("select[name=robot]", BURGER.name)
    page.check("input[name=as_built]")
    # as built: the preset's rate, encoders and motors are the placeholders; its body fills the robot table
    assert placeholder(page, "control.rate") == f"{BURGER.control_rate:g}"
    assert placeholder(page, "sensors.encoder_ticks") == str(BURGER.encoder_ticks)
    assert page.is_disabled("[data-field='robot.mass'] input")
    assert page.locator("[data-part=motor]").is_visible()
    page.select_option("select[name='trajectory.type']", "circle")
    fill(page, "trajectory.radius", "0.5")
    fill(page, "trajectory.omega", "0.2")  # 0.1 m/s, within the Burger's 0.22 m/s
    fill(page, "duration", "2")
    fill(page, "dt", "0.001")  # does not divide 1/30 s: the API names the steps that do
    page.click("button[data-action=submit]")
    dt_error = page.locator("[data-field='dt'] .field-error")
    dt_error.wait_for()
    nearest = f"{1 / (BURGER.control_rate * 34):.6g}"
    assert "30 Hz" in dt_error.inner_text() and nearest in dt_error.inner_text(), dt_error.inner_text()
    screenshot(page, "new-experiment-as-built-dt-refused")

    fill(page, "dt", "")
    _, run = server.submit_from(page, timeout=120_000)
    run_id, scenario = run["id"], run["scenario"]
    assert scenario["robot_preset"] == BURGER.name and scenario["as_built"] is True
    assert scenario["control"]["rate"] == BURGER.control_rate
    assert scenario["dt"] == step_for(BURGER.control_rate)
    assert scenario["sensors"]["encoder_ticks"] == BURGER.encoder_ticks
    assert scenario["actuator"]["type"] == "dc_motor"
    assert scenario["actuator"]["current_limit"] == BURGER.motor.current_limit

    layers = page.locator(f"[data-table=job-runs] tr[data-run='{run_id}'] [data-layers]")
    text = layers.inner_text()
    assert f"{BURGER.name} as built" in text and "30 Hz" in text
    assert f"encoders {BURGER.encoder_ticks}/rev" in text
    assert "DC motors" in text and f"dt {step_for(30.0) * 1e3:.4g} ms" in text
    screenshot(page, "job-as-built-30-hz")
