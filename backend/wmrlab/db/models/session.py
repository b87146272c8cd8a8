"""Dashboard sessions and one-time login codes: only the SHA-256 of each secret is stored.

A session is what the dashboard's cookie names: opened by logging in with a token (it has that token's scope
and ends with it) or by a one-time login code (the operator's, admin). Both expire.
"""

from __future__ import annotations

from datetime import datetime

from sqlalchemy import ForeignKey, Integer, String
from sqlalchemy.orm import Mapped, mapped_column

from wmrlab.db.models.base import NEVER_REUSED_IDS, Base, UTCDateTime, utcnow


class ApiSession(Base):
    __tablename__ = "api_sessions"

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    secret_hash: Mapped[str] = mapped_column(String(64), unique=True)  # sha256 hex of the cookie's value
    name: Mapped[str] = mapped_column(String(64))  # the token's name, or "operator" for a one-time login
    scope: Mapped[str] = mapped_column(String(8))  # read | write | admin
    token_id: Mapped[int | None] = mapped_column(ForeignKey("api_tokens.id", ondelete="CASCADE"), index=True)
    created_at: Mapped[datetime] = mapped_column(UTCDateTime, default=utcnow)
    expires_at: Mapped[datetime] = mapped_column(UTCDateTime, index=True)
    last_used_at: Mapped[datetime | None] = mapped_column(UTCDateTime)

    __table_args__ = NEVER_REUSED_IDS


class LoginCode(Base):
    __tablename__ = "login_codes"

    id: Mapped[int] = mapped_column(Integer, primary_key=True)
    code_hash: Mapped[str] = mapped_column(String(64), unique=True)
    expires_at: Mapped[datetime] = mapped_column(UTCDateTime)

    __table_args__ = NEVER_REUSED_IDS
