"""GET /api/robots: the presets the scenario form offers, with what `as_built = true` adds to each."""

from __future__ import annotations

from wmrlab.scenario import ScenarioSpec, robots


def test_every_preset_is_listed_with_the_tables_as_built_adds(client):
    listed = {r["name"]: r for r in client.get("/api/robots").json()}
    assert list(listed) == list(robots.names())
    burger = listed["turtlebot3_burger"]
    # the tables the scenario model itself adds for robot = "turtlebot3_burger", as_built = true
    spec = ScenarioSpec.parse({"controller": "bsc", "robot": "turtlebot3_burger", "as_built": True})
    assert burger["as_built"]["control"] == {"rate": spec.control.rate}
    assert burger["as_built"]["sensors"] == {"encoder_ticks": spec.sensors.encoder_ticks}
    assert burger["as_built"]["actuator"] == spec.actuator.model_dump(mode="json")
    assert burger["robot"]["mass"] == spec.robot.mass
    assert burger["max_speed"] == robots.get("turtlebot3_burger").max_speed
    assert "control" not in listed["thesis"]["as_built"]  # the thesis's robot has no rate of its own

