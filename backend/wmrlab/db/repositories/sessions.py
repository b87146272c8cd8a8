"""Dashboard sessions: opened at login with a random secret (the cookie's value; only its hash is stored),
found while unexpired, listed, revoked one by one or all at once. A session opened with a token is deleted with
the token (foreign key, ON DELETE CASCADE)."""

from __future__ import annotations

import secrets
from dataclasses import dataclass
from datetime import datetime, timedelta

from sqlalchemy import delete, select

from wmrlab.db.engine import Database
from wmrlab.db.models import ApiSession, utcnow
from wmrlab.db.repositories.tokens import SCOPES, note_use, secret_hash
from wmrlab.errors import SpecError, WmrlabError

SESSION_PREFIX = "wms_"
OPERATOR = "operator"  # the name of sessions opened by a one-time login code


@dataclass(frozen=True)
class SessionRecord:
    id: int
    name: str
    scope: str
    token_id: int | None
    created_at: datetime
    expires_at: datetime
    last_used_at: datetime | None


def _record(row: ApiSession) -> SessionRecord:
    return SessionRecord(row.id, row.name, row.scope, row.token_id, row.created_at, row.expires_at,
                         row.last_used_at)


class SessionStore:
    def __init__(self, db: Database):
        self.db = db

    def open(self, name: str, scope: str, lifetime: timedelta, token_id: int | None = None) -> tuple[SessionRecord, str]:
        """A new session of `scope` for `lifetime`, and its secret (the cookie's value, returned once)."""
        if scope not in SCOPES:
            raise SpecError("scope", scope, f"allowed: {', '.join(SCOPES)}")
        secret = SESSION_PREFIX + secrets.token_urlsafe(32)
        now = utcnow()
        with self.db.write() as session:
            session.execute(delete(ApiSession).where(ApiSession.expires_at <= now))  # expired ones, as we go
            row = ApiSession(secret_hash=secret_hash(secret), name=name, scope=scope, token_id=token_id,
                             created_at=now, expires_at=now + lifetime)
            session.add(row)
            session.flush()
            return _record(row), secret

    def find(self, secret: str) -> SessionRecord | None:
        """The unexpired session with this secret, if any (its last use noted, at most once a minute)."""
        if not secret.startswith(SESSION_PREFIX):
            return None
        now = utcnow()
        with self.db.read() as session:
            row = session.scalars(select(ApiSession).where(ApiSession.secret_hash == secret_hash(secret),
                                                           ApiSession.expires_at > now)).one_or_none()
            if row is None:
                return None
            record = _record(row)
        note_use(self.db, ApiSession, record.id, record.last_used_at)
        return record

    def list(self) -> list[SessionRecord]:
        """The unexpired sessions, oldest first."""
        with self.db.read() as session:
            rows = session.scalars(select(ApiSession).where(ApiSession.expires_at > utcnow()).order_by(ApiSession.id))
            return [_record(r) for r in rows]

    def revoke(self, session_id: int) -> None:
        with self.db.write() as session:
            if session.execute(delete(ApiSession).where(ApiSession.id == session_id)).rowcount == 0:
                raise WmrlabError(f"no session {session_id} (see `wmrlab token sessions`)")

    def revoke_secret(self, secret: str) -> bool:
        """End the session with this secret (logout); whether there was one."""
        with self.db.write() as session:
            return session.execute(delete(ApiSession).where(ApiSession.secret_hash == secret_hash(secret))).rowcount > 0

    def revoke_all(self) -> int:
        with self.db.write() as session:
            return session.execute(delete(ApiSession)).rowcount
