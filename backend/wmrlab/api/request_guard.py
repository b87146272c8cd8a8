"""Requests that must not reach the routes even without authentication: a Host header that does not name this
server (DNS rebinding: 400), and a state-changing request from another web origin (cross-site requests: 403).

The Host must be localhost, 127.0.0.1, [::1], the configured host, or one of `allowed_hosts`; served on every
address (0.0.0.0, ::) the machine's own names and addresses count too. A POST, PUT, PATCH or DELETE whose
Origin is not this server, or that a browser marks as cross-site (Sec-Fetch-Site), is refused; clients that
are not browsers send neither header and pass.
"""

from __future__ import annotations

import ipaddress
import re
import socket
from urllib.parse import urlsplit

from starlette.types import ASGIApp, Receive, Scope, Send

from wmrlab.api.asgi_errors import send_errors
from wmrlab.settings import Settings

_SAFE_METHODS = ("GET", "HEAD", "OPTIONS")
_UNSPECIFIED = ("0.0.0.0", "::", "")


def accepted_hosts(settings: Settings) -> frozenset[str]:
    names = {"localhost", "127.0.0.1", "::1", settings.host.strip("[]").lower()}
    names |= {h.strip().strip("[]").lower() for h in settings.allowed_hosts.split(",") if h.strip()}
    if settings.host in _UNSPECIFIED:
        names |= _own_names()
    return frozenset(names - {""})


def _own_names() -> set[str]:
    names = {socket.gethostname().lower(), socket.getfqdn().lower()}
    try:
        names |= {info[4][0].lower() for info in socket.getaddrinfo(socket.gethostname(), None)}
    except OSError:
        pass
    return names


_HOST = re.compile(r"(?:\[(?P<ipv6>[0-9a-f:.]+)\]|(?P<name>[a-z0-9](?:[a-z0-9.-]{0,252}[a-z0-9])?))(?::[0-9]{1,5})?")


def host_name(value: str) -> str:
    """The name in a Host header or an Origin's netloc, without port or IPv6 brackets; "" for anything else
    (`[::1]evil.example`, a user part, a path, an unbracketed IPv6 address), which names no server."""
    match = _HOST.fullmatch(value.strip().lower())
    if match is None:
        return ""
    if match["ipv6"] is not None:
        try:
            return str(ipaddress.IPv6Address(match["ipv6"]))
        except ValueError:
            return ""
    return match["name"]


class RequestGuardMiddleware:
    def __init__(self, app: ASGIApp, settings: Settings):
        self.app = app
        self.hosts = accepted_hosts(settings)

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] not in ("http", "websocket"):
            await self.app(scope, receive, send)
            return
        headers = {k.decode("latin-1"): v.decode("latin-1") for k, v in scope.get("headers") or []}
        host = headers.get("host", "")
        if host_name(host) not in self.hosts:
            await _refuse(send, 400, "header Host", host,
                          "does not name this server; allowed: " + ", ".join(sorted(self.hosts))
                          + " (more with WMRLAB_ALLOWED_HOSTS)")
            return
        if scope.get("method", "GET") not in _SAFE_METHODS:
            origin, site = headers.get("origin"), headers.get("sec-fetch-site")
            if origin is not None and (origin == "null" or urlsplit(origin).netloc.lower() != host.lower()):
                await _refuse(send, 403, "header Origin", origin,
                              f"a {scope['method']} from another origin is refused; this server is {host}")
                return
            if origin is None and site not in (None, "same-origin", "none"):
                await _refuse(send, 403, "header Sec-Fetch-Site", site,
                              f"a cross-site {scope['method']} is refused")
                return
        await self.app(scope, receive, send)


async def _refuse(send: Send, status: int, field: str, value: str, message: str) -> None:
    await send_errors(send, status, [{"field": field, "value": value, "message": message}])
