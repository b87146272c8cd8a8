"""wmrlab: simulate, GA-tune and compare trajectory-tracking controllers for two-wheeled mobile robots.

`import wmrlab` stays cheap: the Python API (`wmrlab.simulate`, `tune`, `campaign`, `presets`, `preset`,
`plot`, `connect`, `open`; see `wmrlab.lab`) is imported on first use.
"""

from __future__ import annotations

from typing import Any

__version__ = "0.1.0"

# Bumped whenever a change alters simulation results; part of every run's provenance hash.
MODEL_VERSION = "3"

_API = ("simulate", "tune", "campaign", "presets", "preset", "plot", "connect", "open")
__all__ = ["MODEL_VERSION", "__version__", *_API]


def __getattr__(name: str) -> Any:
    if name in _API:
        from wmrlab import lab

        return getattr(lab, name)
    raise AttributeError(f"module 'wmrlab' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted([*globals(), *_API])
