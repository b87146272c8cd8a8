"""The dashboard's sessions against a real `wmrlab serve`, on SQLite and PostgreSQL: the cookie holds a session id,
never the token; logout, `wmrlab token revoke-session` and revoking the token end a session on the server (a
replayed cookie is refused); sessions and login codes expire; login attempts are rate-limited; an open event
stream ends when its token or session is revoked."""

from __future__ import annotations

import json
import time
from contextlib import closing
from datetime import timedelta

import httpx
import pytest

from tests.api.live import LiveServer
from tests.api.test_access import SIMULATION, wmrlab
from tests.databases import backend_params, fresh_database
from wmrlab.db import Database
from wmrlab.db.repositories.login_codes import LoginCodes
from wmrlab.db.repositories.sessions import SessionStore
from wmrlab.db.repositories.tokens import TokenStore

@pytest.fixture(scope="module", params=backend_params())
def served(request, tmp_path_factory):
    """A server requiring tokens (the API only: a submitted job stays queued) and its database's URL."""
    directory = tmp_path_factory.mktemp("sessions")
    with fresh_database(request.param, directory) as url:
        env = {"WMRLAB_SESSION_HOURS": "2", "WMRLAB_LOGIN_ATTEMPTS_PER_MINUTE": "1000"}
        server = LiveServer(url, directory / "server.log", workers=0, env=env, auth="required")
        try:
            yield server, url
        finally:
            server.stop()


def token(url: str, name: str, scope: str) -> str:
    """A new token's secret, made in the database (`wmrlab token create` has tests of its own)."""
    database = Database(url)
    try:
        return TokenStore(database).create(name, scope)[1]
    finally:
        database.dispose()


def sessions(url: str) -> list[list[str]]:
    listed = wmrlab("token", "sessions", "--db", url)
    assert listed.returncode == 0, listed.stderr
    return [line.split("\t") for line in listed.stdout.splitlines()]


def logged_in(server: LiveServer, secret: str) -> tuple[httpx.Client, str]:
    """A browser-like client with the session cookie of a login with `secret`, and the cookie's value."""
    browser = httpx.Client(base_url=server.url, timeout=30)
    response = browser.post("/api/login", json={"token": secret})
    assert response.status_code == 200, response.text
    return browser, browser.cookies["wmrlab_session"]


def replay(server: LiveServer, cookie: str, path: str = "/api/runs") -> int:
    with httpx.Client(base_url=server.url, timeout=30, cookies={"wmrlab_session": cookie}) as other:
        return other.get(path).status_code


def test_the_cookie_holds_a_session_id_never_the_token_and_logout_revokes_it(served):
    server, url = served
    secret = token(url, "logout-reader", "read")
    browser, cookie = logged_in(server, secret)
    with closing(browser):
        assert cookie.startswith("wms_") and secret not in cookie and secret[4:] not in cookie
        assert browser.get("/api/runs").status_code == 200
        assert browser.get("/api/session").json() == {"auth": "required", "name": "logout-reader", "scope": "read",
                                                      "session": True}
        bearer = httpx.get(f"{server.url}/api/session", headers={"Authorization": f"Bearer {secret}"})
        assert bearer.json()["session"] is False
        assert [s[1:3] for s in sessions(url) if s[1] == "logout-reader"] == [["logout-reader", "read"]]
        assert browser.post("/api/logout").status_code == 204
    assert replay(server, cookie) == 401  # the stolen cookie is worth nothing after logout
    assert not [s for s in sessions(url) if s[1] == "logout-reader"]
    assert replay(server, secret) == 401  # nor is a token put in the cookie: it names no session


def test_a_session_is_revoked_by_id_and_with_its_token(served):
    server, url = served
    secret = token(url, "revoked-writer", "write")
    first, cookie_a = logged_in(server, secret)
    second, cookie_b = logged_in(server, secret)
    first.close(), second.close()
    ids = [s[0] for s in sessions(url) if s[1] == "revoked-writer"]
    assert len(ids) == 2
    revoked = wmrlab("token", "revoke-session", ids[0], "--db", url)
    assert revoked.returncode == 0 and "revoked" in revoked.stdout
    assert replay(server, cookie_a) == 401 and replay(server, cookie_b) == 200
    assert wmrlab("token", "revoke-session", ids[0], "--db", url).returncode == 1  # gone already
    assert wmrlab("token", "revoke", "revoked-writer", "--db", url).returncode == 0
    assert replay(server, cookie_b) == 401
    assert not [s for s in sessions(url) if s[1] == "revoked-writer"]


def test_an_admin_lists_and_revokes_sessions_through_the_api(served):
    server, url = served
    admin = {"Authorization": f"Bearer {token(url, 'session-admin', 'admin')}"}
    reader_secret = token(url, "listed-reader", "read")
    browser, cookie = logged_in(server, reader_secret)
    with closing(browser):
        assert browser.get("/api/sessions").status_code == 403  # a read session may not see the others
    with httpx.Client(base_url=server.url, timeout=30, headers=admin) as client:
        listed = [s for s in client.get("/api/sessions").json() if s["name"] == "listed-reader"]
        assert len(listed) == 1 and listed[0]["scope"] == "read" and "secret" not in str(listed[0])
        assert cookie not in client.get("/api/sessions").text
        assert client.delete(f"/api/sessions/{listed[0]['id']}").status_code == 204
        assert client.delete(f"/api/sessions/{listed[0]['id']}").status_code == 404
    assert replay(server, cookie) == 401


def test_sessions_expire(served):
    server, url = served
    browser = httpx.Client(base_url=server.url, timeout=30)
    with closing(browser):
        login = browser.post("/api/login", json={"token": token(url, "expiring", "read")})
    assert 7190 <= int(login.headers["set-cookie"].split("Max-Age=")[1].split(";")[0]) <= 7200  # WMRLAB_SESSION_HOURS
    database = Database(url)
    try:
        _, short = SessionStore(database).open("expiring", "read", timedelta(seconds=1))
    finally:
        database.dispose()
    assert replay(server, short) == 200
    time.sleep(1.5)
    assert replay(server, short) == 401
    assert [s[1] for s in sessions(url) if s[1] == "expiring"] == ["expiring"]  # the login's, still open


def test_a_login_code_works_once_and_not_after_it_expires(served):
    server, url = served
    printed = wmrlab("token", "login-url", "--db", url, "--port", str(server.port))
    assert printed.returncode == 0, printed.stderr
    address = printed.stdout.strip()
    assert address.startswith(f"http://127.0.0.1:{server.port}/login?code=")
    with httpx.Client(timeout=30) as browser:
        assert browser.get(address, follow_redirects=False).status_code == 303
        assert browser.cookies["wmrlab_session"].startswith("wms_")
    with httpx.Client(timeout=30) as again:
        assert "set-cookie" not in again.get(address, follow_redirects=False).headers
    database = Database(url)
    try:
        short = LoginCodes(database).issue(timedelta(seconds=1))
    finally:
        database.dispose()
    time.sleep(1.5)
    with httpx.Client(timeout=30) as late:
        response = late.get(f"{server.url}/login?code={short}", follow_redirects=False)
        assert response.status_code == 200 and "set-cookie" not in response.headers


def _stream_ends_on_revocation(server: LiveServer, client: httpx.Client, revoke) -> list[str]:
    """The events of a queued job's stream, read until it ends; `revoke` runs once the stream is open."""
    job = client.post("/api/jobs", json=SIMULATION)
    assert job.status_code == 202, job.text
    events = []
    with client.stream("GET", f"/api/jobs/{job.json()['id']}/events", timeout=60) as stream:
        assert stream.status_code == 200
        lines = stream.iter_lines()
        events.append(next(line for line in lines if line.startswith("event:")))  # the queued status
        revoke()
        for line in lines:  # a stream that stays open past the read timeout fails the test
            if line.startswith("event:"):
                events.append(line)
            elif line.startswith("data:") and events[-1] == "event: revoked":
                assert json.loads(line[5:])["job_id"] == job.json()["id"]
    return events


def test_an_open_event_stream_ends_when_its_token_is_revoked(served):
    server, url = served
    secret = token(url, "streaming-token", "write")
    with httpx.Client(base_url=server.url, headers={"Authorization": f"Bearer {secret}"}) as client:
        events = _stream_ends_on_revocation(
            server, client, lambda: wmrlab("token", "revoke", "streaming-token", "--db", url))
    assert events[-1] == "event: revoked"


def test_an_open_event_stream_ends_when_its_session_is_revoked(served):
    server, url = served
    browser, _ = logged_in(server, token(url, "streaming-session", "write"))

    def revoke():
        (session_id,) = [s[0] for s in sessions(url) if s[1] == "streaming-session"]
        assert wmrlab("token", "revoke-session", session_id, "--db", url).returncode == 0

    with closing(browser):
        events = _stream_ends_on_revocation(server, browser, revoke)
    assert events[-1] == "event: revoked"


def test_login_attempts_are_rate_limited_per_address(tmp_path):
    with fresh_database("sqlite", tmp_path) as url:
        secret = token(url, "patient", "read")
        server = LiveServer(url, tmp_path / "server.log", workers=0, auth="required",
                            env={"WMRLAB_LOGIN_ATTEMPTS_PER_MINUTE": "3"})
        try:
            with httpx.Client(base_url=server.url, timeout=30) as guesser:
                answers = [guesser.post("/api/login", json={"token": f"wmr_guess{i}"}) for i in range(3)]
                assert [a.status_code for a in answers] == [401, 401, 401]
                limited = guesser.post("/api/login", json={"token": secret})  # even the right one, now
                assert limited.status_code == 429 and int(limited.headers["retry-after"]) >= 1
                assert limited.json()["detail"][0]["field"] == "client"
                code = guesser.get("/login?code=guess", follow_redirects=False)
                assert code.status_code == 429 and "set-cookie" not in code.headers
        finally:
            server.stop()
