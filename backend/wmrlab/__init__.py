"""wmrlab: simulate, GA-tune and compare trajectory-tracking controllers for two-wheeled mobile robots.

`import wmrlab` stays cheap: the Python API (`wmrlab.simulate`, `tune`, `campaign`, `presets`, `preset`,
`plot`, `log`, `connect`, `open`, `controller`; see `wmrlab.lab`) is imported on first use.

Examples
--------
>>> import wmrlab
>>> run = wmrlab.simulate("thesis/linear-origin-bsc_npid")
>>> run.metrics["rms_epose"] < 0.05
True
"""

from __future__ import annotations

__version__ = "0.1.0"

# Bumped whenever a change alters simulation results; part of every run's provenance hash.
MODEL_VERSION = "5"

_API = ("simulate", "tune", "campaign", "presets", "preset", "plot", "log", "connect", "open", "controller")
__all__ = ["MODEL_VERSION", "__version__", *_API]


def __getattr__(name: str) -> object:
    if name in _API:
        from wmrlab import lab

        return getattr(lab, name)
    raise AttributeError(f"module 'wmrlab' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted([*globals(), *_API])
