"""API models made from the db's record types (`wmrlab.db.records`): a stored row's fields are declared once,
where the repositories hand them out; a public model adds only what the API computes (labels, verdicts) and
leaves out what it does not serve."""

from __future__ import annotations

import dataclasses
from collections.abc import Collection, Mapping
from typing import Any, get_type_hints

from pydantic import BaseModel, Field, create_model


def record_fields(record: type, *, exclude: Collection[str] = (), include: Collection[str] | None = None,
                  descriptions: Mapping[str, str] | None = None, name: str | None = None) -> type[BaseModel]:
    """A pydantic model with the fields of the dataclass `record` (types, defaults), only those of `include`
    when given, less `exclude`, to derive a public model from:
    `class RunSummary(record_fields(RunRecord, exclude=...)): label: str`."""
    hints = get_type_hints(record)
    fields: dict[str, Any] = {}
    for f in dataclasses.fields(record):
        if f.name in exclude or (include is not None and f.name not in include):
            continue
        info: dict[str, Any] = {"description": (descriptions or {}).get(f.name)}
        if f.default is not dataclasses.MISSING:
            info["default"] = f.default
        elif f.default_factory is not dataclasses.MISSING:
            info["default_factory"] = f.default_factory
        fields[f.name] = (hints[f.name], Field(**info))
    return create_model(name or f"{record.__name__}Fields", __module__=__name__, **fields)
