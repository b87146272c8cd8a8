"""pdflatex on rendered tables wrapped in a minimal document (shared by the export tests of every area)."""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import pytest

from wmrlab.reports.render import latex_document


def compile_latex(body: str, directory: Path) -> str:
    """Compile `body` in `directory`; fails the test when pdflatex fails, returns the log. Skips where
    pdflatex is missing outside CI (.ci/run installs it)."""
    if shutil.which("pdflatex") is None:
        if os.environ.get("CI"):
            pytest.fail("pdflatex is missing; .ci/run installs texlive-latex-base and texlive-latex-recommended")
        pytest.skip("pdflatex is not installed (apt-get install texlive-latex-base texlive-latex-recommended)")
    (directory / "tables.tex").write_text(latex_document(body), encoding="utf-8")
    done = subprocess.run(["pdflatex", "-interaction=nonstopmode", "-halt-on-error", "tables.tex"],
                          cwd=directory, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, f"pdflatex failed:\n{done.stdout[-3000:]}"
    assert (directory / "tables.pdf").stat().st_size > 0
    return (directory / "tables.log").read_text(errors="replace")
