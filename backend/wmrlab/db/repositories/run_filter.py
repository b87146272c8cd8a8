"""Which runs a listing shows: equality filters, free-text search over name, tags and notes, and ranges of a
metric or a numeric column — all as SQL, so the database narrows the rows before a page is cut."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from sqlalchemy import or_, select

from wmrlab.db.models import Run, RunTag
from wmrlab.db.records import RUN_METRICS, RUN_REALISM_METRICS

# The columns a range may bound: every metric, and the scenario's numbers kept as columns.
RANGEABLE: tuple[str, ...] = RUN_METRICS + RUN_REALISM_METRICS + ("duration", "dt", "disturbance_amplitude")
MAX_SEARCH_WORDS = 8


@dataclass(frozen=True)
class ValueRange:
    """low ≤ column ≤ high (either bound may be open); a run whose value is NULL (not finite) is outside."""

    column: str
    low: float | None = None
    high: float | None = None

    def __post_init__(self):
        if self.column not in RANGEABLE:
            raise ValueError(f"range: unknown column {self.column!r}")


@dataclass(frozen=True)
class RunFilter:
    controller: str | None = None
    trajectory: str | None = None
    tag: str | None = None
    job_id: int | None = None
    tuning_id: int | None = None
    scenario_hash: str | None = None
    content_hash: str | None = None
    ids: Sequence[int] | None = None
    # every word appears (case-insensitively) in the name, one of the tags or the notes
    text: str | None = None
    ranges: Sequence[ValueRange] = ()


def search_words(text: str | None) -> list[str]:
    return (text or "").split()[:MAX_SEARCH_WORDS]


def filtered(query, where: RunFilter):
    """`query` (a select over runs) narrowed to the runs `where` admits."""
    for name in ("controller", "trajectory", "job_id", "tuning_id", "scenario_hash", "content_hash"):
        value = getattr(where, name)
        if value is not None:
            query = query.where(getattr(Run, name) == value)
    if where.tag is not None:
        query = query.where(Run.id.in_(select(RunTag.run_id).where(RunTag.tag == where.tag)))
    if where.ids is not None:
        query = query.where(Run.id.in_(list(where.ids)))
    for word in search_words(where.text):
        tagged = select(RunTag.run_id).where(RunTag.tag.icontains(word, autoescape=True))
        query = query.where(or_(Run.name.icontains(word, autoescape=True),
                                Run.notes.icontains(word, autoescape=True), Run.id.in_(tagged)))
    for bound in where.ranges:
        column = getattr(Run, bound.column)
        query = query.where(column.is_not(None))
        if bound.low is not None:
            query = query.where(column >= bound.low)
        if bound.high is not None:
            query = query.where(column <= bound.high)
    return query
