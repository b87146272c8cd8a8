"""One-time login codes: issued by `wmrlab serve` (or `wmrlab token login-url`) for the operator's browser,
valid once and for minutes only. Only their hashes are stored; redeeming deletes the row in the same statement
that finds it, so two requests racing with one code cannot both win."""

from __future__ import annotations

import secrets
from datetime import timedelta

from sqlalchemy import delete

from wmrlab.db.engine import Database
from wmrlab.db.models import LoginCode, utcnow
from wmrlab.db.repositories.tokens import secret_hash

CODE_LIFETIME = timedelta(minutes=10)


class LoginCodes:
    def __init__(self, db: Database):
        self.db = db

    def issue(self, lifetime: timedelta = CODE_LIFETIME) -> str:
        """A new code, valid once within `lifetime`."""
        code = secrets.token_urlsafe(24)
        now = utcnow()
        with self.db.write() as session:
            session.execute(delete(LoginCode).where(LoginCode.expires_at <= now))
            session.add(LoginCode(code_hash=secret_hash(code), expires_at=now + lifetime))
        return code

    def redeem(self, code: str) -> bool:
        """Whether `code` was issued, unused and unexpired; it is used up either way."""
        if not code or len(code) > 200:
            return False
        with self.db.write() as session:
            found = session.execute(delete(LoginCode).where(LoginCode.code_hash == secret_hash(code))
                                    .returning(LoginCode.expires_at)).scalar_one_or_none()
        return found is not None and found > utcnow()
