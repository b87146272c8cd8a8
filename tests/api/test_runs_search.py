"""GET /api/runs narrowed on the server: free-text search over name, tags and notes, ranges of a metric, a list
of ids; and the layers each run was simulated with."""

from __future__ import annotations

import pytest

from tests.api.conftest import run_job

LINEAR = {"duration": 1.0, "trajectory": {"type": "linear"}}
CONTROLLERS = ["bsc", "bsc_pid", "bsc_npid"]


@pytest.fixture(scope="module")
def labelled(client):
    """Three runs named "Search Alpha" tagged "searchable", and one with a note; their ids by controller."""
    job = run_job(client, {"kind": "simulate", "scenario": LINEAR, "controllers": CONTROLLERS,
                           "name": "Search Alpha", "tags": ["searchable", "wide_tag"]})
    ids = dict(zip(CONTROLLERS, job["run_ids"]))
    patched = client.patch(f"/api/runs/{ids['bsc_pid']}", json={"notes": "Gamma ray note", "tags": ["searchable"]})
    assert patched.status_code == 200
    return ids


def listed(client, **params) -> list[int]:
    page = client.get("/api/runs", params={"limit": 500, **params})
    assert page.status_code == 200, page.text
    return sorted(r["id"] for r in page.json()["items"])


def test_search_finds_words_in_the_name_tags_and_notes_whatever_their_case(client, labelled):
    everything = sorted(labelled.values())
    assert listed(client, q="search alpha") == everything  # both words in the name
    assert listed(client, q="GAMMA") == [labelled["bsc_pid"]]  # in the notes only
    assert listed(client, q="alpha gamma") == [labelled["bsc_pid"]]  # every word, wherever it is
    assert listed(client, q="wide_tag") == [labelled["bsc"], labelled["bsc_npid"]]  # a tag the patch took off
    assert listed(client, q="searchable", controller="bsc_npid") == [labelled["bsc_npid"]]


def test_search_wildcards_are_taken_literally(client, labelled):
    assert listed(client, q="%") == []
    assert listed(client, q="wide%tag") == []
    assert listed(client, q="w_de") == []  # "_" is no one-character wildcard
    assert labelled["bsc"] in listed(client, q="e_t")  # but a literal "_" is found ("wide_tag")


def test_a_metric_range_keeps_the_runs_within_it(client, labelled):
    runs = client.get("/api/runs", params={"q": "search alpha"}).json()["items"]
    values = sorted(r["metrics"]["rms_epose"] for r in runs)
    low, high = values[0], values[1]  # the two smallest, bounds included
    expected = sorted(r["id"] for r in runs if low <= r["metrics"]["rms_epose"] <= high)
    assert len(expected) == 2
    assert listed(client, q="search alpha", range=f"rms_epose:{low!r}:{high!r}") == expected
    above = sorted(r["id"] for r in runs if r["metrics"]["rms_epose"] >= values[1])
    assert listed(client, q="search alpha", range=f"rms_epose:{values[1]!r}:") == above
    both = listed(client, q="search alpha", range=[f"rms_epose::{high!r}", "duration:1:1"])
    assert both == expected
    assert listed(client, q="search alpha", range="duration:2:") == []


@pytest.mark.parametrize("value", ["rms_epose:1", "password:0:1", "rms_epose:a:1", "rms_epose:nan:", "itae:2:1"])
def test_a_bad_range_names_the_field_and_what_is_allowed(client, value):
    response = client.get("/api/runs", params={"range": value})
    assert response.status_code == 422
    (error,) = response.json()["detail"]
    assert error["field"] == "range" and error["value"] == value and error["message"]


def test_ids_list_only_the_runs_named_that_are_stored(client, labelled):
    two = [labelled["bsc"], labelled["bsc_npid"]]
    assert listed(client, ids=f"{two[0]},{two[1]},999999") == two
    assert client.get("/api/runs", params={"ids": "1;2"}).json()["detail"][0]["field"] == "ids"


def test_each_run_says_which_layers_it_was_simulated_with(client, labelled):
    thesis = client.get(f"/api/runs/{labelled['bsc']}").json()["layers"]
    assert thesis == {"control_rate": None, "control_delay": 0, "encoder_ticks": None, "pose_noise": None,
                      "actuator": "ideal", "robot_preset": None, "as_built": False, "engine": "wmrlab"}
    built = {"duration": 0.5, "trajectory": {"type": "linear"}, "control": {"rate": 100, "delay": 1},
             "sensors": {"encoder_ticks": 2048}, "actuator": {"type": "dc_motor"}}
    job = run_job(client, {"kind": "simulate", "scenario": built, "controllers": ["bsc"], "name": "layered run"})
    (row,) = client.get("/api/runs", params={"q": "layered run"}).json()["items"]
    assert row["id"] == job["run_ids"][0]
    assert row["layers"] == {"control_rate": 100.0, "control_delay": 1, "encoder_ticks": 2048, "pose_noise": None,
                             "actuator": "dc_motor", "robot_preset": None, "as_built": False, "engine": "wmrlab"}
