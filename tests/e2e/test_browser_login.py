"""The browser's login and logout against a server that requires tokens: the page logged in through the
one-time address shows "Log out"; logging out ends the session on the server, so the old cookie is refused
and the dashboard sends the browser back to the login page."""

from __future__ import annotations

import re

import httpx
from playwright.sync_api import expect


def test_logging_out_ends_the_session_on_the_server(page, server):
    page.goto(server.url("/runs"))
    logout = page.locator("#logout")
    expect(logout).to_have_text("Log out operator")  # filled once the page has read its session
    (cookie,) = [c["value"] for c in page.context.cookies(server.base_url) if c["name"] == "wmrlab_session"]
    assert httpx.get(server.url("/api/runs"), cookies={"wmrlab_session": cookie}).status_code == 200
    logout.click()
    # the login page; a request of the page that meets the ended session on the way may add where it was
    page.wait_for_url(re.compile(re.escape(server.url("/login")) + r"(\?next=%2Fruns)?$"))
    assert httpx.get(server.url("/api/runs"), cookies={"wmrlab_session": cookie}).status_code == 401
    page.goto(server.url("/runs"))
    page.wait_for_url(server.url("/login?next=%2Fruns"))


def test_a_token_pasted_into_the_login_form_opens_a_session(page, server):
    page.context.clear_cookies()
    page.goto(server.url("/login?next=/jobs"))
    page.fill("#token", server.http.headers["Authorization"].split()[1])
    page.click("button[type=submit]")
    page.wait_for_url(server.url("/jobs"))
    expect(page.locator("#logout")).to_have_text("Log out e2e")
