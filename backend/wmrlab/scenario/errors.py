"""Turning pydantic's validation errors into messages that name the field, the value and what is allowed."""

from __future__ import annotations

from pydantic import ValidationError
from pydantic_core import PydanticCustomError

from wmrlab.core import trajectories
from wmrlab.errors import UsageError, short_value


class SpecValidationError(UsageError, ValueError):
    """One or more invalid fields; `errors` is a list of {field, value, message}."""

    def __init__(self, errors: list[dict]):
        self.errors = [{**e, "value": short_value(e["value"])} if "value" in e else e for e in errors]
        super().__init__("; ".join(_line(e) for e in self.errors))


def _line(error: dict) -> str:
    if error.get("value", _MISSING) is _MISSING:
        return f"{error['field']}: {error['message']}"
    return f"{error['field']}: got {error['value']!r}; {error['message']}"


_MISSING = object()

FIELD_ERROR = "wmrlab_field"


def field_error(field: str, value, allowed: str) -> PydanticCustomError:
    """An error raised from a model validator that still names its field and value."""
    return PydanticCustomError(FIELD_ERROR, allowed, {"field": field, "value": value})


def describe_errors(exc: ValidationError, prefix: str = "") -> list[dict]:
    """pydantic errors as {field, value, message}, the field as a dotted path."""
    out = []
    for err in exc.errors(include_url=False):
        loc = _path(err["loc"])
        ctx = err.get("ctx") or {}
        if err["type"] == FIELD_ERROR:
            loc = loc + [ctx["field"]]
        field = ".".join(([prefix] if prefix else []) + loc) or (prefix or "body")
        message = err["msg"]
        if err["type"] == "extra_forbidden":
            message = "unknown field"
        entry = {"field": field, "message": _allowed(message, err)}
        if err["type"] == FIELD_ERROR:
            entry["value"] = ctx["value"]
        elif err["type"] != "missing":
            entry["value"] = err.get("input")
        out.append(entry)
    return out


# Discriminated unions add their tag to the error location: ("trajectory", "eight", "ax").
_UNION_TAGS = {"trajectory": set(trajectories.names()),
               "optimizer": {"ga", "de", "cmaes", "tpe", "random", "nsga2"}}


# ... and in lists of them: ("optimizers", 0, "de", "strategy").
_LIST_UNION_TAGS = {"optimizers": _UNION_TAGS["optimizer"]}


def _path(loc: tuple) -> list[str]:
    parts: list[str] = []
    for part in loc:
        if parts and part in _UNION_TAGS.get(parts[-1], ()):
            continue
        if len(parts) >= 2 and parts[-1].isdigit() and part in _LIST_UNION_TAGS.get(parts[-2], ()):
            continue
        parts.append(str(part))
    return parts


def _allowed(message: str, err: dict) -> str:
    ctx = err.get("ctx") or {}
    if err["type"] == "literal_error" and "expected" in ctx:
        return f"allowed: {ctx['expected']}"
    if message.startswith("Value error, "):
        return message[len("Value error, "):]
    return message


def raise_for(exc: ValidationError, prefix: str = "") -> None:
    raise SpecValidationError(describe_errors(exc, prefix)) from None
