"""The `controller` field type: any name in the controller registry, checked when a document is validated.

Behaves like `Literal[<registered names>]` — the same `literal_error` (so the same "allowed: 'a', 'b' or 'c'"
message and 422 body) and the same JSON schema enum — but reads the registry at validation time, so that a
controller registered later (a plug-in, a test's) is accepted without rebuilding the models.
"""

from __future__ import annotations

from typing import Annotated, Any

from pydantic import Field, GetCoreSchemaHandler, GetJsonSchemaHandler
from pydantic_core import PydanticCustomError, core_schema

from wmrlab.core import controllers


def expected_names() -> str:
    """The registered names as pydantic words a Literal's error: "'a', 'b' or 'c'"."""
    quoted = [repr(name) for name in controllers.names()]
    return quoted[0] if len(quoted) == 1 else f"{', '.join(quoted[:-1])} or {quoted[-1]}"


def _registered(value: Any) -> str:
    if isinstance(value, str) and value in controllers.names():
        return value
    raise PydanticCustomError("literal_error", "Input should be {expected}", {"expected": expected_names()})


class _RegisteredController:
    @classmethod
    def __get_pydantic_core_schema__(cls, source: Any, handler: GetCoreSchemaHandler) -> core_schema.CoreSchema:
        return core_schema.no_info_plain_validator_function(
            _registered, serialization=core_schema.plain_serializer_function_ser_schema(str))

    @classmethod
    def __get_pydantic_json_schema__(cls, schema: core_schema.CoreSchema, handler: GetJsonSchemaHandler) -> dict:
        return {"enum": list(controllers.names()), "type": "string"}


ControllerName = Annotated[str, _RegisteredController]


def _at_most_registered(value: list[str]) -> list[str]:
    limit = len(controllers.names())
    if len(value) > limit:
        raise PydanticCustomError("too_long", "List should have at most {max_length} items after validation, not "
                                  "{actual_length}",
                                  {"field_type": "List", "max_length": limit, "actual_length": len(value)})
    return value


class _AtMostRegistered:
    """A list of controllers holds at most as many as are registered (each at most once)."""

    @classmethod
    def __get_pydantic_core_schema__(cls, source: Any, handler: GetCoreSchemaHandler) -> core_schema.CoreSchema:
        return core_schema.no_info_after_validator_function(_at_most_registered, handler(source))

    @classmethod
    def __get_pydantic_json_schema__(cls, schema: core_schema.CoreSchema, handler: GetJsonSchemaHandler) -> dict:
        out = handler(schema)
        out["maxItems"] = len(controllers.names())
        return out


ControllerList = Annotated[list[ControllerName], Field(min_length=1), _AtMostRegistered]
