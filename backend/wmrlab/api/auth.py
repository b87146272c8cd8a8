"""Who may do what: API tokens (`Authorization: Bearer`) and the dashboard's sessions (a cookie), and their scopes.

read may GET; write may also submit, cancel and edit (POST, PUT, PATCH); admin may also delete. Without a
valid credential the API answers 401, beyond its scope 403, both as the API's JSON errors; a browser asking
for a dashboard page is sent to /login instead. The login page, logout and the static files need no
credential; /api/health answers everyone, in full only with one (routes.service). With `--auth off` (tests,
a trusted machine) everyone is admin.

The cookie holds a session id, never a token: a session is stored on the server (wmrlab.db.repositories.
sessions), opened by logging in with a token or with a one-time login code, and ends at logout, at its expiry,
when it is revoked, or when the token it was opened with is revoked.
"""

from __future__ import annotations

import threading
import time
from dataclasses import dataclass
from http.cookies import SimpleCookie
from urllib.parse import quote

import anyio
from starlette.requests import Request
from starlette.types import ASGIApp, Receive, Scope, Send

from wmrlab.api.asgi_errors import send_errors
from wmrlab.db.repositories.sessions import SESSION_PREFIX, SessionStore
from wmrlab.db.repositories.tokens import TokenStore, scope_allows

COOKIE = "wmrlab_session"
HEALTH = "/api/health"
_PUBLIC = ("/api/login", "/api/logout", "/login", "/static/")
_RECHECK_SECONDS = 1.0  # how long a "still valid" answer is reused (event streams ask every second)


def needed_scope(method: str) -> str:
    if method in ("GET", "HEAD", "OPTIONS"):
        return "read"
    return "admin" if method == "DELETE" else "write"


@dataclass(frozen=True)
class Identity:
    scope: str
    name: str  # the token's name (also of a session opened with it), or "operator"
    token_id: int | None = None
    session: bool = False


class Authenticator:
    """The identity of a secret (a stored token, or a session's id), or None. Looked up on every request (one
    indexed read), so a revoked token or session is refused at once."""

    def __init__(self, tokens: TokenStore, sessions: SessionStore):
        self.tokens = tokens
        self.sessions = sessions
        self._checked: dict[str, tuple[float, bool]] = {}
        self._lock = threading.Lock()

    def identify(self, secret: str) -> Identity | None:
        if secret.startswith(SESSION_PREFIX):
            session = self.sessions.find(secret)
            return Identity(session.scope, session.name, session.token_id, True) if session else None
        token = self.tokens.find(secret)
        return Identity(token.scope, token.name, token.id) if token else None

    def recently_checked(self, secret: str) -> bool | None:
        """The answer of `still_valid` within the last second, else None."""
        with self._lock:
            when, valid = self._checked.get(secret, (-_RECHECK_SECONDS, True))
        return valid if time.monotonic() - when < _RECHECK_SECONDS else None

    def still_valid(self, secret: str) -> bool:
        """Whether the secret still identifies anyone; the answer is reused for a second, so that many open
        event streams of one client cost one read a second between them."""
        valid = self.recently_checked(secret)
        if valid is not None:
            return valid
        now = time.monotonic()
        valid = self.identify(secret) is not None
        with self._lock:
            if len(self._checked) > 10_000:
                self._checked.clear()
            self._checked[secret] = (now, valid)
        return valid


def presented_secret(headers: dict[str, str]) -> str | None:
    """The bearer token of the Authorization header, else the dashboard's session cookie (a session id only: a
    token put into the cookie is no credential, so that a cookie is never worth a token)."""
    authorization = headers.get("authorization", "")
    if authorization[:7].lower() == "bearer ":
        return authorization[7:].strip() or None
    cookie = SimpleCookie()
    try:
        cookie.load(headers.get("cookie", ""))
    except Exception:  # a malformed Cookie header is no credential
        return None
    value = cookie[COOKIE].value if COOKIE in cookie else ""
    return value if value.startswith(SESSION_PREFIX) else None


def granted_scope(request: Request) -> str | None:
    """The scope the request's credential grants ("admin" for all with auth off), None without one."""
    return getattr(request.state, "auth_scope", None)


async def credential_revoked(request: Request) -> bool:
    """Whether the credential this request was let in with has since been revoked or expired (for long answers
    such as event streams). Never with auth off."""
    secret = getattr(request.state, "credential", None)
    if secret is None:
        return False
    authenticator = request.app.state.authenticator
    valid = authenticator.recently_checked(secret)
    if valid is None:
        valid = await anyio.to_thread.run_sync(authenticator.still_valid, secret)
    return not valid


class AuthMiddleware:
    def __init__(self, app: ASGIApp, authenticator: Authenticator, required: bool):
        self.app = app
        self.authenticator = authenticator
        self.required = required

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        path = scope.get("path", "")
        if scope["type"] != "http" or path.startswith(_PUBLIC):
            await self.app(scope, receive, send)
            return
        state = scope.setdefault("state", {})
        if not self.required:
            state["auth_scope"] = "admin"
            await self.app(scope, receive, send)
            return
        headers = {k.decode("latin-1"): v.decode("latin-1") for k, v in scope.get("headers") or []}
        secret = presented_secret(headers)
        identity = await anyio.to_thread.run_sync(self.authenticator.identify, secret) if secret else None
        if path == HEALTH:  # open to all, in full only with a credential
            state["auth_scope"] = identity.scope if identity else None
            await self.app(scope, receive, send)
            return
        method, needed = scope["method"], needed_scope(scope["method"])
        if identity is None:
            if method == "GET" and not path.startswith("/api/") and "text/html" in headers.get("accept", ""):
                target = path + ("?" + scope["query_string"].decode("latin-1") if scope.get("query_string") else "")
                await _redirect(send, f"/login?next={quote(target, safe='')}")
                return
            await _error(send, 401, None, "a valid API token is required: send `Authorization: Bearer TOKEN` "
                                          "(create one with `wmrlab token create --name NAME --scope read`) or "
                                          "log in at /login", {b"www-authenticate": b'Bearer realm="wmrlab"'})
            return
        if not scope_allows(identity.scope, needed):
            await _error(send, 403, identity.scope,
                         f"a {identity.scope} token may not {method} {path}; that needs {needed}")
            return
        state.update(auth_scope=identity.scope, token_name=identity.name, credential=secret)
        await self.app(scope, receive, send)


async def _error(send: Send, status: int, value, message: str, extra: dict[bytes, bytes] | None = None) -> None:
    await send_errors(send, status, [{"field": "header Authorization", "value": value, "message": message}], extra)


async def _redirect(send: Send, location: str) -> None:
    await send({"type": "http.response.start", "status": 303,
                "headers": [(b"location", location.encode("latin-1")), (b"content-length", b"0")]})
    await send({"type": "http.response.body", "body": b""})
