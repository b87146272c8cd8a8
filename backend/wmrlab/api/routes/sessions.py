"""/api/sessions: the dashboard's open sessions, listed and revoked by an admin (as `wmrlab token sessions` and
`wmrlab token revoke-session` do on the server's machine)."""

from __future__ import annotations

from datetime import datetime
from typing import Annotated

from fastapi import APIRouter, HTTPException, Path, Request, Response
from pydantic import BaseModel
from starlette.concurrency import run_in_threadpool

from wmrlab.api.auth import granted_scope
from wmrlab.api.schemas.common import ERRORS, ErrorBody
from wmrlab.errors import WmrlabError

router = APIRouter(prefix="/api/sessions", tags=["service"])


class SessionPublic(BaseModel):
    id: int
    name: str  # the token's name, or "operator" for a one-time login
    scope: str
    created_at: datetime
    expires_at: datetime
    last_used_at: datetime | None


def _admin_only(request: Request) -> None:
    scope = granted_scope(request)
    if scope != "admin":
        raise HTTPException(403, [{"field": "header Authorization", "value": scope,
                                   "message": f"a {scope} token may not list sessions; that needs admin"}])


@router.get("", response_model=list[SessionPublic], responses={403: {"model": ErrorBody, "description": "Needs admin"}})
async def list_sessions(request: Request) -> list[SessionPublic]:
    """Every unexpired session, oldest first (never their secrets). Needs an admin token or session."""
    _admin_only(request)
    records = await run_in_threadpool(request.app.state.authenticator.sessions.list)
    return [SessionPublic(id=r.id, name=r.name, scope=r.scope, created_at=r.created_at, expires_at=r.expires_at,
                          last_used_at=r.last_used_at) for r in records]


@router.delete("/{session_id}", status_code=204, responses={404: ERRORS[404]})
async def revoke_session(request: Request, session_id: Annotated[int, Path(ge=1, le=2**62)]) -> Response:
    """End a session: its browser's next request is refused and its event streams close."""
    try:
        await run_in_threadpool(request.app.state.authenticator.sessions.revoke, session_id)
    except WmrlabError as exc:
        raise HTTPException(404, [{"field": "session_id", "value": session_id, "message": str(exc)}]) from None
    return Response(status_code=204)
