"""A log as CSV: a header of named columns, `t` [s] and any of the log channels (`topics.CHANNEL_UNITS`), one
row per sample; an empty cell is a missing value."""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np

from wmrlab.errors import SpecError, UsageError
from wmrlab.logs.stream import Stream
from wmrlab.logs.topics import CHANNEL_UNITS

CSV_TOPIC = "csv"
MAX_CSV_BYTES = 512 * 1024 * 1024


def _number(cell: str, row: int, column: str) -> float:
    if cell.strip() == "":
        return math.nan
    try:
        value = float(cell)
    except ValueError:
        raise SpecError(f"row {row}.{column}", cell, "allowed: a number or an empty cell") from None
    if not math.isfinite(value):
        raise SpecError(f"row {row}.{column}", cell, "allowed: a finite number or an empty cell")
    return value


def read_csv(path: Path) -> tuple[Stream, list[str]]:
    """The CSV's stream (its columns that are log channels) and the names of the columns it ignores."""
    if path.stat().st_size > MAX_CSV_BYTES:
        raise UsageError(f"{path}: larger than {MAX_CSV_BYTES // 2**20} MiB")
    try:
        return _read(path)
    except (UnicodeDecodeError, csv.Error) as exc:
        raise SpecError("log", path.name,
                        f"allowed: a UTF-8 CSV with a header of named columns ({exc})") from None


def _read(path: Path) -> tuple[Stream, list[str]]:
    with path.open(newline="", encoding="utf-8") as handle:
        rows = csv.reader(handle)
        header = [name.strip() for name in next(rows, [])]
        if "t" not in header:
            raise SpecError("t", header[:20], f"{path.name}: the header needs a `t` column [s] and some of "
                                              f"{', '.join(CHANNEL_UNITS)}")
        used = [name for name in header if name in CHANNEL_UNITS]
        if not used:
            raise SpecError("columns", header[:20], f"allowed: `t` and some of {', '.join(CHANNEL_UNITS)}")
        index = {name: header.index(name) for name in ["t", *used]}
        table = []
        for number, row in enumerate(rows, start=2):
            if not any(cell.strip() for cell in row):
                continue
            if len(row) != len(header):
                raise SpecError(f"row {number}", len(row), f"cells; the header has {len(header)} columns")
            table.append([_number(row[i], number, name) for name, i in index.items()])
    data = np.asarray(table, dtype=float).reshape(len(table), len(index))
    t = data[:, 0]
    if np.isnan(t).any() or (np.diff(t) <= 0).any():
        raise SpecError("t", path.name, "allowed: a time in every row, increasing from row to row")
    values = {name: data[:, i + 1] for i, name in enumerate(used)}
    ignored = [name for name in header if name not in index]
    return Stream(CSV_TOPIC, "csv", t - (t[0] if t.size else 0.0), values), ignored
