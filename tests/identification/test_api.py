"""/api/identifications: a log uploaded as the body (MCAP of known truth) is identified against a preset and
stored: read back, listed, its robot file downloaded (a scenario's robot as it is) and deleted; a body that is
no log, a wrong wheel name, an unknown preset and a body over the service's limit are 4xx naming the field,
and store nothing."""

from __future__ import annotations

import tomllib

import pytest
from fastapi.testclient import TestClient

import wmrlab
from tests.api.conftest import api_settings
from tests.logs.bags import run_channels, write_bag2, write_csv
from wmrlab.api import create_app
from wmrlab.scenario import robots

PLANT = {"mass": 132.0, "inertia": 18.08, "wheel_friction": [0.05, 0.01]}


@pytest.fixture(scope="module")
def service(tmp_path_factory):
    directory = tmp_path_factory.mktemp("service")
    settings = api_settings(directory / "api.sqlite", max_body_bytes=4_000_000)
    with TestClient(create_app(settings, dispatch=False)) as client:
        yield client


@pytest.fixture(scope="module")
def mcap(tmp_path_factory):
    run = wmrlab.simulate({"controller": "bsc", "gains": {"k1": 5.0, "k2": 5.0},
                           "trajectory": {"type": "eight"}, "duration": 20.0, "plant": PLANT})
    directory = write_bag2(tmp_path_factory.mktemp("bag") / "log", run_channels(run, every=10), "mcap")
    return next(directory.glob("*.mcap")).read_bytes()


@pytest.fixture(scope="module")
def posted(service, mcap):
    answer = service.post("/api/identifications", content=mcap,
                          headers={"Content-Type": "application/octet-stream"},
                          params={"format": "mcap", "robot": "thesis", "name": "lab run 7",
                                  "source": "C:\\logs/../run\n7.mcap"})
    assert answer.status_code == 201, answer.text
    return answer.json()


def test_an_uploaded_log_is_identified(posted):
    body = posted
    estimates = {e["name"]: e for e in body["estimates"]}
    assert estimates["effective_mass"]["value"] == pytest.approx(132.0, rel=0.03)
    assert body["robot"]["mass"] == pytest.approx(132.0, rel=0.03)
    assert body["heldout"]["identified"]["rms_v"] < body["heldout"]["base"]["rms_v"]
    assert "\n[robot]\n" in body["robot_file"]
    # the residual plot: v and ω over the log; min/max downsampling keeps each extremum, and no residual of
    # the held-out end can be below its RMS everywhere
    figure = body["residual_figure"]
    traces = {trace["meta"]["channel"]: trace for trace in figure["data"]}
    start = body["heldout"]["from"]
    assert figure["layout"]["shapes"][0]["x0"] == start
    for channel in ("v", "omega"):
        pairs = zip(traces[channel]["x"], traces[channel]["y"])
        held = [abs(y) for x, y in pairs if x >= start and y is not None]
        assert max(held) >= body["heldout"]["identified"][f"rms_{channel}"] > 0
    # the [robot] table is a scenario's robot as it is
    scenario = wmrlab.simulate({"controller": "bsc", "duration": 0.5, "robot": body["robot"]})
    assert scenario.spec.robot.mass == body["robot"]["mass"]


def test_the_identification_is_stored_listed_downloaded_and_deleted(service, posted):
    ident = posted["id"]
    assert (posted["name"], posted["source"], posted["base"]) == ("lab run 7", "run 7.mcap", "thesis")
    stored = service.get(f"/api/identifications/{ident}").json()
    assert stored == posted  # the residual plot drawn again from the stored residuals, too
    listed = service.get("/api/identifications").json()
    brief = next(item for item in listed["items"] if item["id"] == ident)
    assert brief["estimates"] == posted["estimates"] and brief["heldout"] == posted["heldout"]
    download = service.get(f"/api/identifications/{ident}/robot.toml")
    assert download.headers["content-type"].startswith("application/toml")
    assert "attachment" in download.headers["content-disposition"] and "'run 7.mcap'" in download.text
    table = tomllib.loads(download.text)["robot"]
    assert table == {k: v for k, v in posted["robot"].items() if v is not None}
    run = wmrlab.simulate({"controller": "bsc", "duration": 0.5, "robot": table})
    assert run.spec.robot.mass == pytest.approx(posted["robot"]["mass"], rel=1e-12)
    plan = service.get(f"/api/identifications/{ident}/deletion").json()
    assert plan["removes"] == [{"what": "identifications", "count": 1, "text": "1 identification",
                                "ids": [ident]}]
    assert service.delete(f"/api/identifications/{ident}").json() == plan
    for path in (f"/api/identifications/{ident}", f"/api/identifications/{ident}/robot.toml"):
        gone = service.get(path)
        assert gone.status_code == 404
        assert gone.json()["detail"][0]["message"] == f"no identification with id {ident}"
    assert service.delete(f"/api/identifications/{ident}").status_code == 404
    assert ident not in [item["id"] for item in service.get("/api/identifications").json()["items"]]


def test_a_log_with_the_motors_currents_stores_their_constants(service, tmp_path):
    # the thesis robot's own DC motors, logged with currents and voltages at 250 Hz as CSV
    run = wmrlab.simulate({"controller": "bsc", "gains": {"k1": 5.0, "k2": 5.0},
                           "trajectory": {"type": "eight"}, "duration": 6.0, "dt": 0.001,
                           "actuator": {"type": "dc_motor"}})
    log = write_csv(tmp_path / "motors.csv", run_channels(run, every=4)).read_bytes()
    answer = service.post("/api/identifications", params={"format": "csv"}, content=log,
                          headers={"Content-Type": "application/octet-stream"})
    assert answer.status_code == 201, answer.text
    motors = service.get(f"/api/identifications/{answer.json()['id']}").json()["motors"]
    estimates = {e["name"]: e for e in motors["estimates"]}
    motor = robots.get("thesis").motor
    torque_per_amp = motor.gear_ratio * motor.torque_constant
    assert estimates["torque_per_amp"]["value"] == pytest.approx(torque_per_amp, rel=0.01)
    assert estimates["resistance"]["value"] == pytest.approx(motor.resistance, rel=0.01)
    assert motors["motor"]["torque_constant"] == pytest.approx(motor.torque_constant, rel=0.01)


def test_what_is_not_a_log_is_refused_naming_the_field(service, mcap):
    post = service.post
    stored = service.get("/api/identifications").json()["total"]
    headers = {"Content-Type": "application/octet-stream"}
    answer = post("/api/identifications?format=mcap", content=b"not a bag at all", headers=headers)
    assert answer.status_code == 422 and answer.json()["detail"][0]["field"] == "body"
    answer = post("/api/identifications?format=csv", content=b"\xff\xfe\x00garbage", headers=headers)
    assert answer.status_code == 422 and answer.json()["detail"][0]["field"] in ("log", "body", "t")
    answer = post("/api/identifications?format=mcap&wheels=a,b", content=mcap, headers=headers)
    assert answer.status_code == 422 and answer.json()["detail"][0]["field"] == "wheels"
    answer = post("/api/identifications?format=mcap&robot=no_such_robot", content=mcap, headers=headers)
    assert answer.status_code == 422 and answer.json()["detail"][0]["field"] == "robot"
    answer = post("/api/identifications?format=bag", content=b"", headers=headers)
    assert answer.status_code == 422 and answer.json()["detail"][0]["field"] == "body"
    answer = post("/api/identifications?format=csv", content=b"t,v\n" + b"0,1\n" * 1_100_000, headers=headers)
    assert answer.status_code == 413
    assert service.get("/api/identifications").json()["total"] == stored  # nothing partial was stored
