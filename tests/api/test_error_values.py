"""Hostile documents get short, clear errors: a huge value is echoed as a short prefix saying its size (by a
real server and by the CLI, also with --json), and a deeply nested TOML or JSON file is one usage error, not a
traceback."""

from __future__ import annotations

import json
import subprocess
import sys

import httpx
import pytest

from tests.api.test_fair_share import serve
from tests.databases import fresh_database

HUGE = "x" * 100_000


def wmrlab(*args: str, cwd) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "wmrlab.cli.main", *args], capture_output=True, text=True, cwd=cwd)


def test_a_server_echoes_a_prefix_of_a_huge_value(tmp_path):
    with fresh_database("sqlite", tmp_path, migrated=False) as url:
        server = serve(url, tmp_path / "server.log")
        try:
            with httpx.Client(base_url=server.url, timeout=60) as client:
                name = client.post("/api/jobs", json={"kind": "simulate", "scenario": {"controller": HUGE}})
                pose = client.post("/api/jobs", json={"kind": "simulate", "scenario": {
                    "controller": "bsc", "initial_pose": list(range(50_000))}})
        finally:
            server.stop()
    for answer in (name, pose):
        assert answer.status_code == 422 and len(answer.content) < 2_000
    (error,) = name.json()["detail"]
    assert error["field"] == "scenario.controller" and error["value"] == "x" * 100 + "… (100,000 characters)"
    (error,) = pose.json()["detail"]
    assert error["field"] == "scenario.initial_pose" and error["value"].endswith("(list of 50,000 items)")


@pytest.mark.parametrize("json_output", [False, True], ids=["text", "json"])
def test_the_cli_echoes_a_prefix_of_a_huge_value(tmp_path, json_output):
    (tmp_path / "huge.json").write_text(json.dumps({"controller": HUGE}))
    done = wmrlab("simulate", *(["--json"] if json_output else []), "huge.json", cwd=tmp_path)
    assert done.returncode == 2
    out = done.stdout + done.stderr
    assert len(out) < 1_000 and "(100,000 characters)" in out and "Traceback" not in out


@pytest.mark.parametrize("json_output", [False, True], ids=["text", "json"])
@pytest.mark.parametrize("name, text", [("deep.json", '{"a": ' + "[" * 100_000 + "]" * 100_000 + "}"),
                                        ("deep.toml", "a = " + "[" * 5_000 + "]" * 5_000),
                                        ("nested.json", '{"a": ' + "[" * 40 + "]" * 40 + "}")],
                         ids=["json", "toml", "json-40"])
def test_a_deeply_nested_file_is_one_usage_error(tmp_path, name, text, json_output):
    (tmp_path / name).write_text(text)
    done = wmrlab("simulate", *(["--json"] if json_output else []), name, cwd=tmp_path)
    assert done.returncode == 2
    out = (done.stdout + done.stderr).strip()
    assert "Traceback" not in out and len(out.splitlines()) == 1
    message = json.loads(out)["error"]["message"] if json_output else out
    assert f"{name}: nested more than 32 levels deep" in message
