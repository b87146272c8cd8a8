"""Markdown tables of a pydantic model's fields: name, type, default and allowed values, read from the model."""

from __future__ import annotations

import json
import re
import types
import typing
from collections.abc import Iterator

from pydantic import BaseModel
from pydantic.fields import FieldInfo
from pydantic_core import PydanticUndefined

# annotated_types constraint classes and how a table writes them
_BOUNDS = {"Gt": ">", "Ge": "≥", "Lt": "<", "Le": "≤", "MinLen": "length ≥", "MaxLen": "length ≤"}
_ATTRIBUTE = {"Gt": "gt", "Ge": "ge", "Lt": "lt", "Le": "le", "MinLen": "min_length", "MaxLen": "max_length"}


def _models_in(annotation) -> Iterator[type[BaseModel]]:
    """The pydantic models an annotation names, in order (members of unions and containers included)."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        yield annotation
        return
    for argument in typing.get_args(annotation):
        yield from _models_in(argument)


def type_name(annotation) -> str:
    """An annotation as a reader writes it: `float`, `str | None`, `"appendix" | "text"`, `[float, float]`."""
    origin = typing.get_origin(annotation)
    arguments = typing.get_args(annotation)
    if origin is typing.Annotated:
        return type_name(arguments[0])
    if origin is typing.Literal:
        return " | ".join(json.dumps(a) for a in arguments)
    if origin in (typing.Union, types.UnionType):
        return " | ".join(type_name(a) for a in arguments)
    if origin is tuple:
        return "[" + ", ".join(type_name(a) for a in arguments) + "]"
    if origin is list:
        return f"list of {type_name(arguments[0])}"
    if origin is dict:
        return f"table of {type_name(arguments[0])} → {type_name(arguments[1])}"
    if annotation is type(None):
        return "none"
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return f"table ({annotation.__name__})"
    name = getattr(annotation, "__name__", None) or str(annotation)
    return re.sub(r"\b(typing|[a-z_]+(\.[a-z_]+)+)\.", "", name)


def _default(field: FieldInfo) -> str:
    if field.is_required():
        return "required"
    value = field.default_factory() if field.default_factory is not None else field.default
    if value is PydanticUndefined:
        return "required"
    if isinstance(value, BaseModel):
        return "its table's defaults"
    if value is None:
        return "none"
    if isinstance(value, (dict, list, tuple)) and not value:
        return "empty"
    return f"`{json.dumps(value, ensure_ascii=False, default=str)}`"


def _allowed(field: FieldInfo) -> str:
    parts = []
    for item in field.metadata:
        kind = type(item).__name__
        if kind in _BOUNDS:
            bound = getattr(item, _ATTRIBUTE[kind])
            parts.append(f"{_BOUNDS[kind]} {bound if isinstance(bound, int) else format(bound, 'g')}")
    return ", ".join(parts)


def _cell(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


def model_table(model: type[BaseModel], skip: tuple[str, ...] = ()) -> str:
    """One table of `model`'s fields in declaration order (aliases as written in a file)."""
    lines = ["| field | type | default | allowed |", "|---|---|---|---|"]
    for name, field in model.model_fields.items():
        if name in skip or name.startswith("_"):
            continue
        key = field.alias or name
        lines.append(f"| `{key}` | {_cell(type_name(field.annotation))} | {_cell(_default(field))} | "
                     f"{_cell(_allowed(field))} |")
    return "\n".join(lines)


def _summary(model: type[BaseModel]) -> str:
    doc = (model.__doc__ or "").strip()
    return " ".join(doc.split("\n\n")[0].split()) if doc and not doc.startswith("Usage docs") else ""


def model_reference(model: type[BaseModel], skip: tuple[str, ...] = (), level: int = 2) -> str:
    """`model`'s table, then one section per table it nests (each model once, in the order first met)."""
    sections = [model_table(model, skip)]
    seen: set[type[BaseModel]] = {model}
    queue = [(name, m) for name, f in model.model_fields.items() if name not in skip
             for m in _models_in(f.annotation)]
    while queue:
        key, nested = queue.pop(0)
        if nested in seen:
            continue
        seen.add(nested)
        summary = _summary(nested)
        sections.append(f"{'#' * level} `{key}`: {nested.__name__}\n\n" + (f"{summary}\n\n" if summary else "")
                        + model_table(nested))
        queue += [(f"{key}.{name}", m) for name, f in nested.model_fields.items()
                  for m in _models_in(f.annotation)]
    return "\n\n".join(sections)
