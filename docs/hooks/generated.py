"""MkDocs hook: replaces `<!-- generated: KIND [ARGUMENT] -->` in a page by what wmrlab itself declares.

KIND is one of
- `model MODULE:CLASS [skip=FIELD,FIELD]`: the pydantic model's fields and every table it nests;
- `openapi`: the REST reference from `wmrlab.api.app.create_app().openapi()`;
- `controllers`, `trajectories`: the registries as tables; `controller-sections`: each controller's docstring
  and gains; `packages`: wmrlab's top-level packages by their docstrings; `controller-names`,
  `trajectory-names`: inline lists.
An unknown kind or a missing class fails the build.
"""

from __future__ import annotations

import importlib
import re
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import openapi_tables  # noqa: E402
import registry_tables  # noqa: E402
import schema_tables  # noqa: E402

MARKER = re.compile(r"<!-- generated: ([a-z-]+)(?: ([^ ]+))?(?: skip=([\w,]+))? -->")


def _model(path: str, skip: str | None) -> str:
    module, _, name = path.partition(":")
    model = getattr(importlib.import_module(module), name)
    return schema_tables.model_reference(model, tuple(skip.split(",")) if skip else ())


def _openapi() -> str:
    from wmrlab.api.app import create_app

    return openapi_tables.rest_reference(create_app().openapi())


_KINDS = {
    "model": _model,
    "openapi": lambda *_: _openapi(),
    "controllers": lambda *_: registry_tables.controllers_table(),
    "trajectories": lambda *_: registry_tables.trajectories_table(),
    "controller-sections": lambda *_: registry_tables.controller_sections(),
    "packages": lambda *_: registry_tables.packages_table(),
    "controller-names": lambda *_: registry_tables.controller_names(),
    "trajectory-names": lambda *_: registry_tables.trajectory_names(),
}


def expand(markdown: str) -> str:
    """Every marker of `markdown` replaced by its generated text."""
    def replace(match: re.Match) -> str:
        kind, argument, skip = match.groups()
        if kind not in _KINDS:
            raise ValueError(f"generated: unknown kind {kind!r}; allowed: {', '.join(_KINDS)}")
        return _KINDS[kind](argument, skip)

    return MARKER.sub(replace, markdown)


def on_page_markdown(markdown: str, **_kwargs) -> str:
    return expand(markdown)
