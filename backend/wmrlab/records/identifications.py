"""A stored identification's record: the labels it was uploaded with, the result as
`wmrlab.identification.Identification.as_dict()` holds it, the robot file's text and the residuals."""

from __future__ import annotations

from dataclasses import dataclass
from datetime import datetime
from typing import Any


@dataclass(frozen=True)
class IdentificationRecord:
    id: int
    name: str | None
    base: str  # the base robot preset
    source: str  # the log file's name as uploaded (a label)
    client: str | None  # who uploaded it
    result: dict[str, Any]  # estimates, notes, refinement, fit, heldout, log, robot, confidence, …
    created_at: datetime
    robot_file: str | None = None  # None in a listing
    residuals: dict[str, list[float | None]] | None = None  # t, v, omega; None in a listing
