"""`wmrlab robots` shows each preset's body and what `as_built = true` beside it adds."""

from __future__ import annotations

import json

from tests.cli_runner import cli_runner

from wmrlab.cli.main import app
from wmrlab.scenario import robots
from wmrlab.scenario.schema import ScenarioSpec


def test_the_json_listing_holds_the_tables_as_built_adds_and_they_are_what_a_scenario_gets():
    listed = {p["name"]: p for p in json.loads(cli_runner().invoke(app, ["robots", "--json"]).output)}
    assert set(listed) == set(robots.names())
    for name, entry in listed.items():
        spec = ScenarioSpec.parse({"controller": "bsc", "robot": name, "as_built": True})
        tables = entry["as_built"]
        assert tables["actuator"] == spec.actuator.model_dump(mode="json") == robots.get(name).motor.as_dict()
        assert tables.get("control", {}).get("rate") == spec.control.rate == robots.get(name).control_rate
        assert tables.get("sensors", {}).get("encoder_ticks") == spec.sensors.encoder_ticks


def test_the_table_says_what_as_built_adds_for_every_preset():
    text = cli_runner().invoke(app, ["robots"]).output
    for preset in robots.all():
        line = next(line for line in text.splitlines() if f'robot = "{preset.name}") adds' in line)
        assert "[actuator] its DC motors" in line
        assert ("[control] rate" in line) == (preset.control_rate is not None)
    burger = next(line for line in text.splitlines() if 'robot = "turtlebot3_burger") adds' in line)
    assert "[control] rate 30 Hz (dt 0.980392 ms unless set)" in burger and "encoder_ticks 4096" in burger
