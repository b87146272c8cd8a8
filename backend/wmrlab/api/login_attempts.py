"""Login attempts rate-limited per client address: a token or a login code cannot be guessed at speed.

Every attempt counts (a bucket of `login_attempts_per_minute` refilled at that rate); past it the login
answers 429 with Retry-After. The address is the peer's own (a reverse proxy's clients share its bucket).
"""

from __future__ import annotations

import math

from fastapi import HTTPException, Request

from wmrlab.api.admission import SubmissionRate


class LoginAttempts(SubmissionRate):
    """A bucket of login attempts per client address (in this server's memory)."""


def admit_login(request: Request) -> None:
    """Count one login attempt of the request's address; 429 with Retry-After beyond the allowed rate."""
    address = request.client.host if request.client else "unknown"
    wait = request.app.state.login_attempts.take(address)
    if wait > 0:
        raise HTTPException(429, [{"field": "client", "value": address,
                                   "message": "too many login attempts from this address "
                                              f"(WMRLAB_LOGIN_ATTEMPTS_PER_MINUTE); retry in {wait:.0f} s"}],
                            headers={"Retry-After": str(max(1, math.ceil(wait)))})
