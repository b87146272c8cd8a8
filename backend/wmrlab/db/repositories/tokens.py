"""API tokens: created with a random secret shown once, found by the secret's hash, listed, revoked."""

from __future__ import annotations

import hashlib
import re
import secrets
from dataclasses import dataclass
from datetime import datetime, timedelta

from sqlalchemy import delete, func, select, update
from sqlalchemy.exc import DBAPIError, IntegrityError

from wmrlab.db.engine import Database
from wmrlab.db.errors import ConflictError
from wmrlab.db.models import ApiToken, utcnow
from wmrlab.errors import SpecError, WmrlabError

SCOPES = ("read", "write", "admin")  # each allows what the one before it does, and more
SECRET_PREFIX = "wmr_"
_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.@-]{0,63}")
_LAST_USED_RESOLUTION = timedelta(minutes=1)  # last_used_at is written at most once a minute per token


@dataclass(frozen=True)
class TokenRecord:
    id: int
    name: str
    scope: str
    created_at: datetime
    last_used_at: datetime | None


def secret_hash(secret: str) -> str:
    """SHA-256 of the secret: the secrets are 256 random bits, so a fast hash is as good as a slow one."""
    return hashlib.sha256(secret.encode("utf-8", "replace")).hexdigest()


def scope_allows(scope: str, needed: str) -> bool:
    return SCOPES.index(scope) >= SCOPES.index(needed)


def note_use(db: Database, model, row_id: int, last_used_at: datetime | None) -> None:
    """Set `last_used_at` of a token's or a session's row to now, unless it was set less than a minute ago."""
    now = utcnow()
    if last_used_at is not None and now - last_used_at <= _LAST_USED_RESOLUTION:
        return
    try:
        with db.write() as session:
            session.execute(update(model).where(model.id == row_id).values(last_used_at=now))
    except DBAPIError:  # a database that takes no writes still authenticates its readers
        pass


def _record(row: ApiToken) -> TokenRecord:
    return TokenRecord(row.id, row.name, row.scope, row.created_at, row.last_used_at)


class TokenStore:
    def __init__(self, db: Database):
        self.db = db

    def create(self, name: str, scope: str) -> tuple[TokenRecord, str]:
        """A new token and its secret (returned once; only its hash is stored)."""
        if not _NAME.fullmatch(name or ""):
            raise SpecError("name", name, "1–64 letters, digits or _ . @ -, starting with a letter or digit")
        if scope not in SCOPES:
            raise SpecError("scope", scope, f"allowed: {', '.join(SCOPES)}")
        secret = SECRET_PREFIX + secrets.token_urlsafe(32)
        try:
            with self.db.write() as session:
                row = ApiToken(name=name, scope=scope, secret_hash=secret_hash(secret), created_at=utcnow())
                session.add(row)
                session.flush()
                return _record(row), secret
        except IntegrityError:
            raise ConflictError(f"a token named {name!r} exists; revoke it first or choose another name") from None

    def find(self, secret: str) -> TokenRecord | None:
        """The token with this secret, if any (its last use noted, at most once a minute)."""
        if not secret.startswith(SECRET_PREFIX):
            return None
        digest = secret_hash(secret)
        with self.db.read() as session:
            row = session.scalars(select(ApiToken).where(ApiToken.secret_hash == digest)).one_or_none()
            if row is None:
                return None
            record = _record(row)
        note_use(self.db, ApiToken, record.id, record.last_used_at)
        return record

    def list(self) -> list[TokenRecord]:
        with self.db.read() as session:
            return [_record(r) for r in session.scalars(select(ApiToken).order_by(ApiToken.id))]

    def count(self) -> int:
        with self.db.read() as session:
            return int(session.scalar(select(func.count(ApiToken.id))) or 0)

    def revoke(self, name: str) -> None:
        """Delete the token, and with it the dashboard sessions opened with it (ON DELETE CASCADE)."""
        with self.db.write() as session:
            if session.execute(delete(ApiToken).where(ApiToken.name == name)).rowcount == 0:
                raise WmrlabError(f"no token named {name!r} (see `wmrlab token list`)")
