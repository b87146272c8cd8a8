"""Reading scenario and tuning documents from JSON or TOML files."""

from __future__ import annotations

import json
import tomllib
from pathlib import Path

from wmrlab.errors import UsageError
from wmrlab.scenario.engine import inline_model_file
from wmrlab.scenario.presets import resolve
from wmrlab.scenario.robot_file import inline_robot_file


MAX_DEPTH = 32  # arrays and tables within one another in a document (the deepest shipped one has 6)


def depth(value) -> int:
    """How deep lists and dicts nest in `value` (0 for a scalar), counted without recursion."""
    deepest, stack = 0, [(value, 1)]
    while stack:
        item, level = stack.pop()
        children = item.values() if isinstance(item, dict) else item if isinstance(item, list) else None
        if children is None:
            continue
        deepest = max(deepest, level)
        if level <= MAX_DEPTH:
            stack.extend((child, level + 1) for child in children)
    return deepest


def load_document(path: str | Path) -> dict:
    """A JSON (.json) or TOML (.toml) file, or a shipped `preset:NAME`, as a dict; errors name the file and
    the position."""
    path = resolve(path)
    if not path.is_file():
        raise UsageError(f"{path}: no such file")
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError as exc:
        raise UsageError(f"{path}: not UTF-8 text (byte {exc.start})") from None
    except OSError as exc:
        raise UsageError(f"{path}: cannot be read ({exc.strerror})") from None
    try:
        if path.suffix.lower() == ".toml":
            data = tomllib.loads(text)
        elif path.suffix.lower() == ".json":
            data = json.loads(text)
        else:
            raise UsageError(f"{path}: unknown file type {path.suffix!r}; allowed: .json, .toml")
    except (json.JSONDecodeError, tomllib.TOMLDecodeError) as exc:
        raise UsageError(f"{path}: not valid {path.suffix[1:].upper()}: {exc}") from None
    except RecursionError:  # the parser's own recursion: far deeper than MAX_DEPTH
        raise UsageError(f"{path}: nested more than {MAX_DEPTH} levels deep (arrays or tables within one "
                         "another); a scenario or tuning document needs a few") from None
    if depth(data) > MAX_DEPTH:
        raise UsageError(f"{path}: nested more than {MAX_DEPTH} levels deep (arrays or tables within one "
                         "another); a scenario or tuning document needs a few")
    if not isinstance(data, dict):
        raise UsageError(f"{path}: expected an object at the top level, got {type(data).__name__}")
    return inline_robot_file(inline_model_file(data, path.parent), path.parent)


def load_scenario(path: str | Path):
    from wmrlab.scenario.schema import ScenarioSpec

    return ScenarioSpec.parse(load_document(path))
