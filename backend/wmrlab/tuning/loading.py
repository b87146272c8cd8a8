"""Reading a tuning spec file."""

from __future__ import annotations

from pathlib import Path

from wmrlab.scenario import load_document
from wmrlab.tuning.spec import TuningSpec


def load_tuning_spec(path: str | Path) -> TuningSpec:
    """A tuning spec file; scenario paths inside it are relative to the file."""
    path = Path(path)
    return TuningSpec.parse(load_document(path), base_dir=path.parent)
