"""Who may do what: API tokens and their scopes, the dashboard's login, the Host and Origin checks, the
security headers, and `wmrlab serve` refusing to listen beyond loopback without a token."""

from __future__ import annotations

import subprocess
import sys

import pytest
from fastapi.testclient import TestClient

from tests.api.conftest import api_settings
from tests.api.live import free_port
from tests.databases import fresh_database
from wmrlab.api import create_app
from wmrlab.db import Database
from wmrlab.db.repositories.tokens import TokenStore

SIMULATION = {"kind": "simulate", "scenario": {"controller": "bsc", "duration": 0.1}}


def wmrlab(*args: str, env: dict | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", "from wmrlab.cli.main import main; main()", *args],
                          capture_output=True, text=True, timeout=60, env=env)


@pytest.fixture(scope="module")
def secured(tmp_path_factory):
    """A service that requires tokens, with one token of each scope (their secrets by scope)."""
    with fresh_database("sqlite", tmp_path_factory.mktemp("auth")) as url:
        secrets = {}
        for scope in ("read", "write", "admin"):
            made = wmrlab("token", "create", "--name", f"{scope}-token", "--scope", scope, "--db", url)
            assert made.returncode == 0, made.stderr
            secrets[scope] = made.stdout.strip().splitlines()[-1]
        with TestClient(create_app(api_settings(url, auth="required"))) as client:
            yield client, secrets, url


def bearer(secret: str) -> dict:
    return {"Authorization": f"Bearer {secret}"}


def test_token_create_prints_the_secret_last_and_stores_only_its_hash(secured):
    _, secrets, url = secured
    assert all(s.startswith("wmr_") and len(s) > 40 for s in secrets.values())
    database = Database(url)
    try:
        with database.engine.connect() as connection:
            stored = " ".join(str(row) for row in connection.exec_driver_sql("SELECT * FROM api_tokens"))
        assert not any(secret in stored or secret[4:] in stored for secret in secrets.values())
    finally:
        database.dispose()
    listed = wmrlab("token", "list", "--db", url)
    assert [line.split("\t")[:2] for line in listed.stdout.splitlines()] == [
        ["read-token", "read"], ["write-token", "write"], ["admin-token", "admin"]]
    duplicate = wmrlab("token", "create", "--name", "read-token", "--db", url)
    assert duplicate.returncode == 1 and "exists" in duplicate.stderr


def test_without_a_valid_token_the_api_answers_401_as_json(secured):
    client, _, _ = secured
    for headers in ({}, bearer("wmr_not-a-token"), bearer("garbage")):
        response = client.get("/api/runs", headers=headers)
        assert response.status_code == 401 and response.headers["www-authenticate"].startswith("Bearer")
        (error,) = response.json()["detail"]
        assert error["field"] == "header Authorization" and "wmrlab token create" in error["message"]
    assert client.get("/api/health").json() == {"status": "ok"}  # health, login page and static files are open
    assert client.get("/login").status_code == 200 and client.get("/static/js/login.js").status_code == 200


def test_each_scope_may_do_what_it_names_and_no_more(secured):
    client, secrets, _ = secured
    read, write, admin = (bearer(secrets[s]) for s in ("read", "write", "admin"))
    assert client.get("/api/runs", headers=read).status_code == 200
    refused = client.post("/api/jobs", json=SIMULATION, headers=read)
    assert refused.status_code == 403 and "needs write" in refused.json()["detail"][0]["message"]
    submitted = client.post("/api/jobs", json=SIMULATION, headers=write)
    assert submitted.status_code == 202
    run_id = _wait_run(client, submitted.json()["id"], read)
    assert client.patch(f"/api/runs/{run_id}", json={"notes": "n"}, headers=write).status_code == 200
    assert client.delete(f"/api/runs/{run_id}", headers=write).status_code == 403
    assert client.delete(f"/api/runs/{run_id}", headers=admin).status_code in (200, 204)


def _wait_run(client, job_id: int, headers: dict) -> int:
    import time

    for _ in range(600):
        job = client.get(f"/api/jobs/{job_id}", headers=headers).json()
        if job["status"] == "succeeded":
            return job["run_ids"][0]
        time.sleep(0.05)
    raise AssertionError(job)


def test_a_revoked_token_is_refused_at_once(secured):
    client, _, url = secured
    database = Database(url)
    try:
        _, secret = TokenStore(database).create("short-lived", "read")
        assert client.get("/api/runs", headers=bearer(secret)).status_code == 200
        revoked = wmrlab("token", "revoke", "short-lived", "--db", url)
        assert revoked.returncode == 0, revoked.stderr
        assert client.get("/api/runs", headers=bearer(secret)).status_code == 401
    finally:
        database.dispose()


def test_the_dashboard_logs_in_with_a_token_into_an_httponly_strict_cookie(secured):
    client, secrets, _ = secured
    page = client.get("/runs?tag=x", headers={"Accept": "text/html"}, follow_redirects=False)
    assert page.status_code == 303 and page.headers["location"] == "/login?next=%2Fruns%3Ftag%3Dx"
    bad = client.post("/api/login", json={"token": "wmr_wrong"})
    assert bad.status_code == 401 and "set-cookie" not in bad.headers
    good = client.post("/api/login", json={"token": secrets["read"]})
    cookie = good.headers["set-cookie"]
    assert good.status_code == 200 and "HttpOnly" in cookie and "SameSite=strict" in cookie.replace("Strict", "strict")
    assert client.get("/api/runs").status_code == 200  # the cookie is the credential now
    assert client.post("/api/jobs", json=SIMULATION).status_code == 403  # with the read token's scope
    client.post("/api/logout")
    client.cookies.clear()
    assert client.get("/api/runs").status_code == 401


def test_the_one_time_login_address_works_once(secured):
    client, _, _ = secured
    code = client.app.state.login_codes.issue()
    first = client.get(f"/login?code={code}&next=/campaigns", follow_redirects=False)
    assert first.status_code == 303 and first.headers["location"] == "/campaigns"
    assert "HttpOnly" in first.headers["set-cookie"]
    assert client.delete("/api/runs/999999").status_code == 404  # the session is the operator's: admin
    client.cookies.clear()
    again = client.get(f"/login?code={code}", follow_redirects=False)
    assert again.status_code == 200 and "set-cookie" not in again.headers
    elsewhere = client.get(f"/login?code={client.app.state.login_codes.issue()}&next=//evil.example",
                           follow_redirects=False)
    assert elsewhere.headers["location"] == "/runs"
    client.cookies.clear()


def test_with_auth_off_no_token_is_asked_but_host_and_origin_are_checked(client):
    assert client.get("/api/runs").status_code == 200
    wrong_host = client.get("/api/runs", headers={"Host": "evil.example"})
    assert wrong_host.status_code == 400 and wrong_host.json()["detail"][0]["field"] == "header Host"
    assert client.get("/api/runs", headers={"Host": "localhost:8000"}).status_code == 200
    assert client.get("/api/runs", headers={"Host": "[::1]:8000"}).status_code == 200
    job = client.post("/api/jobs", json={**SIMULATION, "scenario": {"controller": "bsc", "duration": 50.0}}).json()
    for headers in ({"Origin": "http://evil.example"}, {"Origin": "null"}, {"Sec-Fetch-Site": "cross-site"}):
        cancel = client.post(f"/api/jobs/{job['id']}/cancel", headers=headers)
        assert cancel.status_code == 403, headers
        assert client.post("/api/campaigns/1/samples/0/runs", headers=headers).status_code == 403
    assert client.get(f"/api/jobs/{job['id']}").json()["cancel_requested"] is False
    same = client.post(f"/api/jobs/{job['id']}/cancel", headers={"Origin": "http://testserver"})
    assert same.status_code in (200, 202) and same.json()["cancel_requested"] is True


def test_every_response_carries_the_security_headers(client):
    for path in ("/api/runs", "/runs", "/static/js/app.js", "/api/runs/999999", "/docs"):
        response = client.get(path)
        assert response.headers["x-frame-options"] == "DENY", path
        assert response.headers["x-content-type-options"] == "nosniff"
        assert response.headers["referrer-policy"] == "no-referrer"
        policy = response.headers["content-security-policy"]
        assert "frame-ancestors 'none'" in policy and "default-src 'self'" in policy
        assert ("'unsafe-inline'" in policy.split("script-src", 1)[1].split(";")[0]) == (path == "/docs")


def test_serve_beyond_loopback_refuses_without_a_token_or_with_auth_off_unless_insecure(tmp_path):
    with fresh_database("sqlite", tmp_path) as url:
        base = ["serve", "--host", "0.0.0.0", "--port", str(free_port()), "--workers", "0", "--db", url]
        no_token = wmrlab(*base, "--auth", "required")
        assert no_token.returncode == 1 and "wmrlab token create" in no_token.stderr
        off = wmrlab(*base, "--auth", "off")
        assert off.returncode == 2 and "--insecure" in off.stderr
