"""The documentation site, built once per test session by the same builder `/guide` uses."""

from __future__ import annotations

from pathlib import Path

import pytest

from wmrlab.api.routes import guide

DOCS = Path(__file__).resolve().parents[2] / "docs"


@pytest.fixture(scope="session")
def built_site(tmp_path_factory) -> Path:
    """docs/ built with warnings as errors (`strict: true` in docs/mkdocs.yml) into a temporary folder."""
    return guide.build_site(DOCS, tmp_path_factory.mktemp("guide") / "site")
