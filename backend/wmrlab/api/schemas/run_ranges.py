"""The `range` parameter of GET /api/runs: `COLUMN:MIN:MAX`, either bound may be empty (`rms_epose::0.5`)."""

from __future__ import annotations

import math

from wmrlab.db.repositories.run_filter import RANGEABLE, ValueRange
from wmrlab.scenario import SpecValidationError

MAX_RANGES = 8
RANGE_HELP = f"COLUMN:MIN:MAX, a bound may be empty; COLUMN one of {', '.join(RANGEABLE)}"


def _bound(text: str, value: str) -> float | None:
    if not text.strip():
        return None
    try:
        number = float(text)
    except ValueError:
        number = math.nan
    if not math.isfinite(number):
        raise SpecValidationError([{"field": "range", "value": value,
                                    "message": f"{text!r} is not a finite number; allowed: {RANGE_HELP}"}])
    return number


def parse_ranges(values: list[str] | None) -> list[ValueRange]:
    out = []
    for value in (values or [])[:MAX_RANGES + 1]:
        parts = value.split(":")
        if len(out) == MAX_RANGES or len(parts) != 3 or parts[0] not in RANGEABLE:
            raise SpecValidationError([{"field": "range", "value": value,
                                        "message": f"allowed: at most {MAX_RANGES}, each {RANGE_HELP}"}])
        low, high = _bound(parts[1], value), _bound(parts[2], value)
        if low is not None and high is not None and low > high:
            raise SpecValidationError([{"field": "range", "value": value, "message": "MIN must not exceed MAX"}])
        out.append(ValueRange(parts[0], low, high))
    return out
