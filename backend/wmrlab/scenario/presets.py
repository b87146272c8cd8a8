"""The presets shipped with wmrlab (`experiments/`): scenario, tuning and campaign files reachable by name.

A preset's name is its path under `experiments/` without the suffix (`thesis/eight-origin-bsc_npid`,
`tuning/bsc_npid`, `campaigns/disturbance-linear`); wherever a command takes a file, `preset:NAME` names one,
from a checkout or an installed wheel alike (`wmrlab.paths.experiments_dir`).
"""

from __future__ import annotations

import difflib
import functools
import json
import re
import tomllib
from dataclasses import dataclass
from pathlib import Path

from wmrlab.errors import SpecError
from wmrlab.paths import experiments_dir

PRESET_PREFIX = "preset:"
_SUFFIXES = (".toml", ".json")
PRESET_KINDS = ("scenario", "tuning", "campaign", "benchmark", "result")


@dataclass(frozen=True)
class Preset:
    """One shipped file: its name, what it is for, its title (the document's `name`) and where it lies."""

    name: str
    kind: str
    title: str | None
    path: Path


def _kind(document: dict) -> str | None:
    """campaign (a base and what varies), benchmark (optimizers over seeds), tuning (GA settings or scenarios
    to tune on), scenario, result (a tuning's result, `wmrlab tune --out`, which campaigns name as a
    controller's `tuning`), or None."""
    if "best_gains" in document:
        return "result"
    if "base" in document or "vary" in document:
        return "campaign"
    if "seeds" in document or "optimizers" in document:
        return "benchmark"
    if {"population", "generations", "bounds", "objective", "scenario", "scenarios"} & document.keys():
        return "tuning"
    if "controller" in document:
        return "scenario"
    return None  # e.g. thesis/tables.toml, the reproduction's table of rows


def _read(path: Path) -> dict:
    text = path.read_text(encoding="utf-8")
    return tomllib.loads(text) if path.suffix == ".toml" else json.loads(text)


def presets(kind: str | None = None) -> list[Preset]:
    """Every shipped preset (of one kind), sorted by name."""
    if kind is not None and kind not in PRESET_KINDS:
        raise SpecError("kind", kind, f"allowed: {', '.join(PRESET_KINDS)}")
    return [p for p in _scan(experiments_dir()) if kind is None or p.kind == kind]


def _scan(root: Path) -> list[Preset]:
    found = []
    for path in sorted(p for p in root.rglob("*") if p.suffix in _SUFFIXES and p.is_file()):
        document = _read(path)
        preset_kind = _kind(document) if isinstance(document, dict) else None
        if preset_kind is None:
            continue
        title = document.get("name")
        found.append(Preset(path.relative_to(root).with_suffix("").as_posix(), preset_kind,
                            title if isinstance(title, str) else None, path))
    return found


_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.+-]{0,99}(/[A-Za-z0-9][A-Za-z0-9_.+-]{0,99}){0,4}")


@functools.cache
def _index(root: Path) -> dict[str, Path]:
    """Every shipped preset under `root` by name (the files do not change while wmrlab runs)."""
    return {preset.name: preset.path for preset in _scan(root)}


def preset_path(name: str) -> Path:
    """The file of preset `name`, a name from the shipped index (`presets()`), never a path.

    Anything else raises a SpecError that names the closest shipped names; it says nothing of files outside
    the index, so it cannot tell whether a path exists.
    """
    name = str(name).removeprefix(PRESET_PREFIX).strip()
    for suffix in _SUFFIXES:
        name = name.removesuffix(suffix)
    index = _index(experiments_dir())
    if _NAME.fullmatch(name) and name in index:
        return index[name]
    close = difflib.get_close_matches(name, list(index), n=3, cutoff=0.5) if len(name) <= 200 else []
    hint = f"did you mean {', '.join(close)}? " if close else ""
    shown = name if len(name) <= 80 else name[:80] + "…"
    raise SpecError("preset", shown, f"not a shipped preset name; {hint}`wmrlab presets list` shows the "
                                     f"{len(index)} presets")


def is_preset(reference: str | Path) -> bool:
    return str(reference).startswith(PRESET_PREFIX)


def resolve(reference: str | Path) -> Path:
    """`preset:NAME` as the preset's file; any other reference as the path it is."""
    return preset_path(str(reference)) if is_preset(reference) else Path(reference)


def _references(document: dict) -> list[str]:
    """The relative file references of a tuning spec or campaign: scenario, scenarios[].scenario, base,
    controllers[].tuning."""
    found = [document.get("scenario"), document.get("base")]
    found += [entry.get("scenario") for entry in document.get("scenarios") or [] if isinstance(entry, dict)]
    found += [entry.get("tuning") for entry in document.get("controllers") or [] if isinstance(entry, dict)]
    tuning = document.get("tuning")
    if isinstance(tuning, dict):
        found += _references(tuning)
    return [ref for ref in found if isinstance(ref, str) and not is_preset(ref)]


def portable_text(path: Path) -> str:
    """The preset's text with each reference to another shipped file rewritten as `preset:NAME`, so that a
    copy elsewhere reads the same documents."""
    text = path.read_text(encoding="utf-8")
    root = experiments_dir().resolve()
    for ref in _references(_read(path)):
        target = (path.parent / ref).resolve()
        if target.is_file() and target.is_relative_to(root):
            name = target.relative_to(root).with_suffix("").as_posix()
            text = text.replace(json.dumps(ref), json.dumps(PRESET_PREFIX + name))
    return text
