"""An identification's "Simulate with this robot": the new-experiment form takes its identified robot (the
table, its wheel inertia, friction and smoothing in fields of their own) and DC motors, the run submitted from
it is simulated with them, and the API's message on a refused identified value sits by that value's field."""

from __future__ import annotations

import re

import pytest

import wmrlab
from tests.logs.bags import run_channels, write_csv
from wmrlab.scenario import robots

MOTOR = robots.get("thesis").motor
PLANT = {"mass": 132.0, "inertia": 18.08, "wheel_friction": [0.05, 0.01]}
ACTUATOR = {"type": "dc_motor", "resistance": 1.15 * MOTOR.resistance, "torque_constant": 0.9 * MOTOR.torque_constant}


@pytest.fixture(scope="module")
def ident(server, tmp_path_factory) -> dict:
    """An identification of a simulated log with DC motor currents, as stored."""
    run = wmrlab.simulate({"controller": "bsc", "gains": {"k1": 5.0, "k2": 5.0}, "trajectory": {"type": "eight"},
                           "duration": 6.0, "plant": PLANT, "actuator": ACTUATOR})
    log = write_csv(tmp_path_factory.mktemp("log") / "motors.csv", run_channels(run, every=4)).read_bytes()
    answer = server.http.post("/api/identifications", params={"format": "csv", "name": "lab robot"}, content=log,
                              headers={"Content-Type": "application/octet-stream"})
    assert answer.status_code == 201, answer.text
    return answer.json()


def test_a_run_from_an_identification_page_simulates_the_identified_robot(page, server, ident, screenshot):
    robot, motor = ident["robot"], ident["motors"]["motor"]
    assert robot["mass"] == pytest.approx(PLANT["mass"], rel=0.03)  # the log's truth, not the base's 120 kg
    assert motor["torque_constant"] == pytest.approx(ACTUATOR["torque_constant"], rel=0.03)

    page.goto(server.url(f"/identifications/{ident['id']}"))
    page.click("[data-action=simulate-robot]")
    page.wait_for_url(re.compile(rf".*/new\?identification={ident['id']}$"))
    summary = page.locator("[data-part=identified-robot]")
    summary.wait_for()
    assert f"identification {ident['id']} (lab robot)" in summary.inner_text() and "friction" in summary.inner_text()
    assert page.input_value("select[name=robot]") == ""  # the table replaces the base preset
    assert page.input_value("select[name='actuator.type']") == "dc_motor"
    page.get_by_role("button", name="only BSC", exact=True).click()
    page.fill("[data-field='duration'] input", "0.5")
    screenshot(page, "new-experiment-identified-robot")
    _, stored = server.submit_from(page)
    scenario = stored["scenario"]
    assert scenario["robot"]["mass"] == robot["mass"] and scenario["robot"]["inertia"] == robot["inertia"]
    assert scenario["robot"]["wheel_friction"] == robot["wheel_friction"]
    assert scenario["actuator"]["type"] == "dc_motor"
    assert scenario["actuator"]["torque_constant"] == motor["torque_constant"]
    assert scenario.get("robot_preset") is None and scenario["duration"] == 0.5


def identified_value(page, path: str) -> float:
    return float(page.input_value(f"input[name='{path}']"))


def test_a_refused_identified_value_is_shown_at_its_own_field_and_can_be_changed(page, server, ident):
    robot, motor = ident["robot"], ident["motors"]["motor"]
    jobs_before = server.http.get("/api/jobs").json()["total"]
    page.goto(server.url(f"/new?identification={ident['id']}"))
    page.locator("[data-part=identified-robot]").wait_for()
    # every identified value the form sends sits in a field of its own, to read and to change
    assert [identified_value(page, f"robot.wheel_friction.{i}") for i in (0, 1)] == robot["wheel_friction"]
    assert identified_value(page, "robot.wheel_inertia") == robot["wheel_inertia"]
    assert identified_value(page, "robot.friction_smoothing") == robot["friction_smoothing"]
    assert identified_value(page, "actuator.torque_constant") == motor["torque_constant"]
    page.get_by_role("button", name="only BSC", exact=True).click()
    page.fill("[data-field='duration'] input", "0.5")
    page.fill("input[name='robot.wheel_friction.0']", "-0.05")  # RobotSpec: each within 0 … 1e5
    page.fill("input[name='actuator.torque_constant']", "-1")  # ActuatorSpec: > 0
    page.click("button[data-action=submit]")

    friction_error = page.locator("[data-field='robot.wheel_friction'] > .field-error")
    friction_error.wait_for()
    assert "allowed" in friction_error.inner_text() and "-0.05" in friction_error.inner_text()
    assert friction_error.get_attribute("data-error-for") == "robot.wheel_friction"
    motor_error = page.locator("[data-field='actuator.torque_constant'] .field-error")
    assert "greater than 0" in motor_error.inner_text() and "-1" in motor_error.inner_text()
    assert page.locator("[data-field=robot] .field-error, .form-errors").count() == 0  # not at the preset
    coulomb = page.locator("input[name='robot.wheel_friction.0']")
    assert coulomb.get_attribute("aria-invalid") == "true"
    assert page.evaluate("document.activeElement.getAttribute('aria-invalid')") == "true"  # the first to fix
    assert re.search(r"/new\?identification=\d+$", page.url)  # nothing was submitted
    assert server.http.get("/api/jobs").json()["total"] == jobs_before

    page.fill("input[name='robot.wheel_friction.0']", "0.04")
    page.fill("input[name='actuator.torque_constant']", str(motor["torque_constant"]))
    with page.expect_request(lambda r: r.method == "POST" and r.url.endswith("/api/jobs")) as sent:
        page.click("button[data-action=submit]")
    page.wait_for_url(re.compile(r".*/jobs/\d+$"))
    scenario = sent.value.post_data_json["scenario"]
    assert scenario["robot"]["wheel_friction"] == [0.04, robot["wheel_friction"][1]]
    assert scenario["robot"]["mass"] == robot["mass"] and scenario["actuator"] == motor
