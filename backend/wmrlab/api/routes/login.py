"""Logging the dashboard in and out: a token pasted into /login, or the one-time address `wmrlab serve` printed.

Either way the server opens a session (stored, expiring) and the browser keeps its id in an HttpOnly,
SameSite=Strict cookie: scripts cannot read it, other sites' pages cannot send it, and it is never the token.
Logout ends the session on the server. Login attempts are rate-limited per address (api.login_attempts).
"""

from __future__ import annotations

from datetime import timedelta

from fastapi import APIRouter, Request
from fastapi.responses import FileResponse, JSONResponse, RedirectResponse, Response
from pydantic import BaseModel, Field
from starlette.concurrency import run_in_threadpool

from wmrlab.api.auth import COOKIE, granted_scope, presented_secret
from wmrlab.api.errors import error_response
from wmrlab.api.login_attempts import admit_login
from wmrlab.db.repositories.sessions import OPERATOR, SESSION_PREFIX
from wmrlab.paths import frontend_dir

router = APIRouter(include_in_schema=False)
api = APIRouter(prefix="/api", tags=["service"])


class LoginBody(BaseModel):
    token: str = Field(min_length=1, max_length=200)


def _safe_next(target: str | None) -> str:
    """Only a path on this server (never `//elsewhere` or a full URL)."""
    if not target or not target.startswith("/") or target.startswith("//") or "\\" in target:
        return "/runs"
    return target


def _open_session(request: Request, response: Response, name: str, scope: str, token_id: int | None) -> Response:
    settings = request.app.state.settings
    lifetime = timedelta(hours=settings.session_hours)
    _, secret = request.app.state.authenticator.sessions.open(name, scope, lifetime, token_id)
    response.set_cookie(COOKIE, secret, httponly=True, samesite="strict", path="/",
                        secure=request.url.scheme == "https", max_age=int(lifetime.total_seconds()))
    return response


def _login_page() -> Response:
    return FileResponse(frontend_dir() / "login.html", media_type="text/html", headers={"Cache-Control": "no-cache"})


@router.get("/login")
def login_page(request: Request, code: str | None = None, next: str | None = None) -> Response:
    """The login form; with `?code=` from `wmrlab serve`'s output, logged in at once as the operator (admin).
    A code works once, within minutes; a used, expired or wrong one shows the form."""
    if code is None:
        return _login_page()
    admit_login(request)
    if not request.app.state.login_codes.redeem(code):
        return _login_page()
    return _open_session(request, RedirectResponse(_safe_next(next), status_code=303), OPERATOR, "admin", None)


@api.post("/login", summary="Exchange an API token for a dashboard session (its id in an HttpOnly cookie)")
def login(request: Request, body: LoginBody) -> Response:
    admit_login(request)
    authenticator = request.app.state.authenticator
    token = authenticator.tokens.find(body.token)  # a token only: a session id opens no second session
    if token is None:
        return error_response(401, [{"field": "token", "value": None, "message": "not a valid API token"}])
    response = JSONResponse({"scope": token.scope, "name": token.name})
    return _open_session(request, response, token.name, token.scope, token.id)


@api.get("/session", summary="Who this request is: the session's or token's name and scope, or auth off")
def session(request: Request) -> dict:
    """`{"auth": "off"}` when the server asks no credential; else the name and scope, and whether the
    credential is the dashboard's session (which /api/logout ends)."""
    name = getattr(request.state, "token_name", None)
    if name is None:
        return {"auth": "off"}
    secret = getattr(request.state, "credential", "") or ""
    return {"auth": "required", "name": name, "scope": granted_scope(request),
            "session": secret.startswith(SESSION_PREFIX)}


@api.post("/logout", summary="End the dashboard's session on the server and forget its cookie")
async def logout(request: Request) -> Response:
    secret = presented_secret({k.lower(): v for k, v in request.headers.items() if k.lower() == "cookie"})
    if secret is not None and secret.startswith(SESSION_PREFIX):
        await run_in_threadpool(request.app.state.authenticator.sessions.revoke_secret, secret)
    response = Response(status_code=204)
    response.delete_cookie(COOKIE, path="/")
    return response
