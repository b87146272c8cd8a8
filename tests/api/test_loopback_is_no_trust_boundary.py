"""Loopback is not a trust boundary: a real `wmrlab serve` on 127.0.0.1, started as the quick start starts it,
asks every local process for a token (a Host header a reverse proxy forwards changes nothing); its one-time
login address logs one browser in; `--auth off` says what it opens; the Host check refuses malformed hosts;
/api/health tells an anonymous client only ok or degraded."""

from __future__ import annotations

import os
import re
import socket

import httpx
import pytest

from tests.api.live import LiveServer
from tests.api.test_access import wmrlab
from tests.databases import fresh_database

LOGIN_URL = re.compile(r"http://\S+/login\?code=(\S+)")
SIMULATION = {"kind": "simulate", "scenario": {"controller": "bsc", "duration": 0.1}}


@pytest.fixture(scope="module")
def served(tmp_path_factory):
    """`wmrlab serve` without --auth (the default) on a database without any token, as the quick start runs it
    (the API only), and a read token's secret created once it runs."""
    directory = tmp_path_factory.mktemp("loopback")
    with fresh_database("sqlite", directory) as url:
        server = LiveServer(url, directory / "server.log", workers=0, auth=None)
        try:
            made = wmrlab("token", "create", "--name", "reader", "--scope", "read", "--db", url)
            assert made.returncode == 0, made.stderr
            yield server, made.stdout.split()[-1]
        finally:
            server.stop()


def test_any_local_process_needs_a_token_even_with_an_allowed_host_header(served):
    server, _ = served
    with server.client() as client:
        for headers in ({}, {"Host": "localhost"}, {"Host": f"127.0.0.1:{server.port}"},
                        {"Host": "localhost", "X-Forwarded-For": "127.0.0.1"}):
            assert client.delete("/api/runs/1", headers=headers).status_code == 401, headers
            assert client.post("/api/jobs", json=SIMULATION, headers=headers).status_code == 401, headers
            assert client.get("/api/runs", headers=headers).status_code == 401, headers


def test_the_printed_login_address_logs_one_browser_in_once_with_a_session_cookie(served):
    server, _ = served
    printed = LOGIN_URL.search(server.log())
    assert printed, server.log()
    with httpx.Client(timeout=30) as browser:
        first = browser.get(printed.group(0), follow_redirects=False)
        assert first.status_code == 303 and first.headers["location"] == "/runs"
        cookie = browser.cookies["wmrlab_session"]
        assert cookie.startswith("wms_") and "HttpOnly" in first.headers["set-cookie"]
        assert browser.get(f"{server.url}/api/runs").status_code == 200
        assert browser.delete(f"{server.url}/api/runs/999999").status_code == 404  # the operator: admin
    with httpx.Client(timeout=30) as other:
        again = other.get(printed.group(0), follow_redirects=False)
        assert again.status_code == 200 and "set-cookie" not in again.headers  # the login form, no session
        assert other.get(f"{server.url}/api/runs").status_code == 401


def test_the_login_code_never_reaches_the_access_log(served):
    server, _ = served
    code = LOGIN_URL.search(server.log()).group(1)
    with httpx.Client(timeout=30) as browser:
        browser.get(f"{server.url}/login?code={code}&next=/campaigns", follow_redirects=False)
        browser.get(f"{server.url}/login?next=/runs&code=another-guess")
    log = server.log()
    access = [line for line in log.splitlines() if "GET /login?" in line]
    assert len(access) >= 2 and all("code=[redacted]" in line for line in access), access
    assert "another-guess" not in log
    assert log.count(code) == 1  # the address `wmrlab serve` printed for its operator, and nowhere else


def test_health_tells_an_anonymous_client_only_its_status(served):
    server, reader = served
    with server.client() as client:
        anonymous = client.get("/api/health")
        assert anonymous.status_code == 200 and anonymous.json() == {"status": "ok"}
        for secret in (socket.gethostname(), str(server.process.pid), "sqlite", str(server.log_path.parent)):
            assert secret not in anonymous.text
        full = client.get("/api/health", headers={"Authorization": f"Bearer {reader}"}).json()
        assert full["status"] == "ok" and full["database"].startswith("sqlite") and "jobs" in full


@pytest.mark.parametrize("host", ["[::1]evil.example", "localhost@evil.example", "127.0.0.1/evil", "::1",
                                  "localhost:8000:1", "[::1]:80x", "evil.example"])
def test_a_malformed_or_foreign_host_is_refused(served, host):
    server, reader = served
    with server.client() as client:
        response = client.get("/api/runs", headers={"Host": host, "Authorization": f"Bearer {reader}"})
        assert response.status_code == 400 and response.json()["detail"][0]["field"] == "header Host"
        assert client.get("/api/runs", headers={"Host": f"[::1]:{server.port}",
                                                "Authorization": f"Bearer {reader}"}).status_code == 200


def test_auth_off_says_when_it_starts_what_it_opens(tmp_path):
    with fresh_database("sqlite", tmp_path) as url:
        server = LiveServer(url, tmp_path / "server.log", workers=0, auth="off")
        try:
            with server.client() as client:
                assert client.delete("/api/runs/999999").status_code == 404  # anyone is admin
            log = server.log()
        finally:
            server.stop()
    assert "authentication is off" in log and "every user of this machine" in log and "delete" in log
    assert not LOGIN_URL.search(log)


def test_the_auto_mode_is_gone_with_a_clear_error(tmp_path):
    with fresh_database("sqlite", tmp_path) as url:
        env = {k: v for k, v in os.environ.items() if k != "WMRLAB_AUTH"}
        refused = wmrlab("serve", "--auth", "auto", "--workers", "0", "--db", url, env=env)
    assert refused.returncode != 0 and "auth" in refused.stderr and "required" in refused.stderr
