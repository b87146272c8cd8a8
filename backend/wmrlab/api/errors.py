"""Every error leaves as {"detail": [{"field", "value", "message"}]} with the status that fits it: invalid
input (a request, a spec, a SpecError from below) 422, an empty selection or a missing id 404, a state conflict
409, an outdated schema 503. Routes raise; they do not translate."""

from __future__ import annotations

import logging
import math
from typing import Any

from fastapi import FastAPI, Request
from fastapi.encoders import jsonable_encoder
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from sqlalchemy.exc import DBAPIError, InternalError, OperationalError
from starlette.exceptions import HTTPException

from wmrlab.db.engine import database_error_message
from wmrlab.db.errors import ConflictError, NotFoundError, SchemaError
from wmrlab.errors import SpecError, short_value
from wmrlab.reports.figures.render import RendererMissing
from wmrlab.records.selection import EmptySelection
from wmrlab.scenario import SpecValidationError, describe_errors

log = logging.getLogger("wmrlab.api")

_SOURCES = ("body", "query", "path", "header", "cookie")
_KINDS = ("simulate", "tune")


def error_response(status: int, errors: list[dict[str, Any]], headers: dict | None = None) -> JSONResponse:
    if isinstance(errors, list):  # a huge value given is echoed as a short prefix
        errors = [{**e, "value": short_value(e["value"])} if isinstance(e, dict) and "value" in e else e
                  for e in errors]
    detail = _finite(jsonable_encoder(errors, custom_encoder={bytes: _text}))
    return JSONResponse({"detail": detail}, status_code=status, headers=headers)


def _finite(value: Any) -> Any:
    """The value given may be NaN or infinite; JSON cannot carry those, so they are echoed as text."""
    if isinstance(value, float) and not math.isfinite(value):
        return str(value)
    if isinstance(value, dict):
        return {k: _finite(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_finite(v) for v in value]
    return value


def _text(value: bytes) -> str:
    return value.decode("utf-8", "replace")[:200]


class _Errors:
    """Lets `describe_errors` read FastAPI's error dicts as it reads a pydantic ValidationError."""

    def __init__(self, errors: list[dict]):
        self._errors = errors

    def errors(self, include_url: bool = False) -> list[dict]:
        return self._errors


def request_errors(exc: RequestValidationError) -> list[dict[str, Any]]:
    out = []
    for err in exc.errors():
        loc = list(err.get("loc", ()))
        source = loc.pop(0) if loc and loc[0] in _SOURCES else "body"
        if source == "body" and loc and loc[0] in _KINDS:
            loc.pop(0)  # the discriminator's tag
        if err.get("type") in ("union_tag_invalid", "union_tag_not_found"):
            value = (err.get("ctx") or {}).get("tag")
            out.append({"field": "kind", "value": value, "message": "allowed: 'simulate', 'tune'"})
            continue
        if err.get("type") == "json_invalid":
            out.append({"field": "body", "value": None,
                        "message": f"not valid JSON: {(err.get('ctx') or {}).get('error', err.get('msg'))}"})
            continue
        if source == "header":
            loc = [f"header {loc[0]}" if loc else "header"]
        (entry,) = describe_errors(_Errors([{**err, "loc": tuple(loc)}]))
        if not loc:
            entry["field"] = "body"
        out.append(entry)
    return out


def spec_error(exc: SpecError) -> dict[str, Any]:
    """A SpecError as the entry of an error body: the field, the value given and what is allowed."""
    return {"field": exc.field, "value": exc.value, "message": exc.allowed}


def install_error_handlers(app: FastAPI) -> None:
    @app.exception_handler(RequestValidationError)
    async def _invalid_request(request: Request, exc: RequestValidationError):
        return error_response(422, request_errors(exc))

    @app.exception_handler(SpecValidationError)
    async def _invalid_spec(request: Request, exc: SpecValidationError):
        return error_response(422, exc.errors)

    @app.exception_handler(SpecError)
    async def _invalid_input(request: Request, exc: SpecError):
        return error_response(422, [spec_error(exc)])

    @app.exception_handler(EmptySelection)
    async def _nothing_selected(request: Request, exc: EmptySelection):
        return error_response(404, [spec_error(exc)])

    @app.exception_handler(NotFoundError)
    async def _not_found(request: Request, exc: NotFoundError):
        return error_response(404, [{"field": exc.field, "value": exc.ident, "message": str(exc)}])

    @app.exception_handler(ConflictError)
    async def _conflict(request: Request, exc: ConflictError):
        return error_response(409, [{"field": "status", "value": None, "message": str(exc)}])

    @app.exception_handler(SchemaError)
    async def _schema(request: Request, exc: SchemaError):
        return error_response(503, [{"field": "database", "value": None, "message": str(exc)}])

    @app.exception_handler(OperationalError)
    @app.exception_handler(InternalError)
    async def _database(request: Request, exc: DBAPIError):
        # unwritable (read-only file or transaction, disk full), unreachable or locked beyond its timeout
        log.error("database error on %s %s: %s", request.method, request.url.path, exc)
        return error_response(503, [{"field": "database", "value": None,
                                     "message": f"the database cannot serve this request now: "
                                                f"{database_error_message(exc)}"}], {"Retry-After": "5"})

    @app.exception_handler(Exception)
    async def _unexpected(request: Request, exc: Exception):
        log.exception("unexpected error on %s %s", request.method, request.url.path)
        return error_response(500, [{"field": "request", "value": request.url.path,
                                     "message": f"internal error ({type(exc).__name__}); see the server's log"}])

    @app.exception_handler(RendererMissing)
    async def _renderer(request: Request, exc: RendererMissing):
        return error_response(503, [{"field": "format", "value": None, "message": str(exc)}])

    @app.exception_handler(HTTPException)
    async def _http(request: Request, exc: HTTPException):
        if isinstance(exc.detail, list):
            return error_response(exc.status_code, exc.detail, exc.headers)
        field = "path" if exc.status_code in (404, 405) else "request"
        return error_response(exc.status_code, [{"field": field, "value": request.url.path,
                                                 "message": str(exc.detail)}], exc.headers)
