"""Errors of the storage layer that callers answer differently (404, 409)."""

from __future__ import annotations

from wmrlab.errors import ConflictError, UsageError, WmrlabError  # noqa: F401 - ConflictError named here too


class NotFoundError(UsageError, LookupError):
    """No row with that id; `field` names the request's field that gave it (`id` unless said otherwise)."""

    def __init__(self, what: str, ident: object, *, field: str = "id", message: str | None = None):
        self.what = what
        self.ident = ident
        self.field = field
        super().__init__(message or f"no {what} with id {ident!r}")


class SchemaError(WmrlabError):
    """The database's schema is not the one this wmrlab needs."""


class MissingDatabaseError(WmrlabError):
    """A read-only use of a database that does not exist (it is never created as a side effect)."""

    def __init__(self, url: str, create_with: str):
        self.url = url
        super().__init__(f"no database at {url}; `{create_with}` creates it")
