"""An identification's "Simulate with this robot": the new-experiment form takes its identified robot (the
table, its wheel friction carried beside the form's fields) and DC motors, and the run submitted from it is
simulated with them."""

from __future__ import annotations

import re

import pytest

import wmrlab
from tests.logs.bags import run_channels, write_csv
from wmrlab.scenario import robots

MOTOR = robots.get("thesis").motor
PLANT = {"mass": 132.0, "inertia": 18.08, "wheel_friction": [0.05, 0.01]}
ACTUATOR = {"type": "dc_motor", "resistance": 1.15 * MOTOR.resistance, "torque_constant": 0.9 * MOTOR.torque_constant}


def test_a_run_from_an_identification_page_simulates_the_identified_robot(page, server, tmp_path, screenshot):
    run = wmrlab.simulate({"controller": "bsc", "gains": {"k1": 5.0, "k2": 5.0}, "trajectory": {"type": "eight"},
                           "duration": 6.0, "plant": PLANT, "actuator": ACTUATOR})
    log = write_csv(tmp_path / "motors.csv", run_channels(run, every=4)).read_bytes()
    answer = server.http.post("/api/identifications", params={"format": "csv", "name": "lab robot"}, content=log,
                              headers={"Content-Type": "application/octet-stream"})
    assert answer.status_code == 201, answer.text
    ident = answer.json()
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
    page.click("button[data-action=submit]")
    page.wait_for_url(re.compile(r".*/jobs/\d+$"))
    page.wait_for_selector(".run-links li", timeout=60_000)

    stored = server.http.get(f"/api/runs/{page.get_attribute('.run-links li', 'data-run')}").json()
    scenario = stored["scenario"]
    assert scenario["robot"]["mass"] == robot["mass"] and scenario["robot"]["inertia"] == robot["inertia"]
    assert scenario["robot"]["wheel_friction"] == robot["wheel_friction"]
    assert scenario["actuator"]["type"] == "dc_motor"
    assert scenario["actuator"]["torque_constant"] == motor["torque_constant"]
    assert scenario.get("robot_preset") is None and scenario["duration"] == 0.5
