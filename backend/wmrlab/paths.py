"""Where the shipped data lives: a source checkout or an installed wheel."""

from __future__ import annotations

from pathlib import Path

_PACKAGE = Path(__file__).resolve().parent
_CHECKOUT = _PACKAGE.parent.parent  # backend/wmrlab -> repository root


def _first_existing(*candidates: Path) -> Path:
    for path in candidates:
        if path.is_dir():
            return path
    return candidates[0]


def experiments_dir() -> Path:
    """Scenario, tuning and campaign presets (`experiments/`)."""
    return _first_existing(_CHECKOUT / "experiments", _PACKAGE / "_experiments")


def frontend_dir() -> Path:
    """The dashboard's static files (`frontend/`)."""
    return _first_existing(_CHECKOUT / "frontend", _PACKAGE / "_frontend")


def repository_root() -> Path:
    return _CHECKOUT
