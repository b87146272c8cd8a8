"""The reproduction's tables as a download (CSV, Markdown, LaTeX, JSON): the thesis page's links, the same
tables `wmrlab reproduce --format markdown|latex` prints."""

from __future__ import annotations

from wmrlab.reports import render
from wmrlab.reports.exports import Export, download_name
from wmrlab.reports.render import MEDIA_TYPES, SUFFIXES
from wmrlab.thesis.reproduction import Reproduction
from wmrlab.thesis.tables import reproduction_tables


def reproduction_download(result: Reproduction, fmt: str = "csv", precision: int = 4) -> Export:
    text = render(reproduction_tables(result), fmt, precision)
    return Export(text.encode("utf-8"), MEDIA_TYPES[fmt], download_name("thesis-tables", SUFFIXES[fmt]))
