"""A selection of stored runs and its errors.

A selection names runs by id, by job, by tag and/or by scenario hash (a unique prefix of at least six hex
digits is enough, as with git); every criterion given must hold (they are combined with AND). Ids that do
not exist and selections that match nothing are errors that say so — an export never silently prints an
empty table. The storage layer reads a selection's records (`wmrlab.db.selection`); the reports name their
files after it.
"""

from __future__ import annotations

from dataclasses import dataclass

from wmrlab.errors import SpecError

MAX_RUNS = 1000  # rows of one export
MAX_ID = 2**62


class SelectionError(SpecError):
    """A selection that names nothing or matches nothing; without a value the message is just what to do."""

    def __init__(self, field: str, value: object, allowed: str):
        super().__init__(field, value, allowed)
        if value is None:
            self.args = (f"{field}: {allowed}",)


class EmptySelection(SelectionError):
    """A well-formed selection that matches no stored run (the REST API answers 404)."""


@dataclass(frozen=True)
class RunSelection:
    runs: tuple[int, ...] = ()
    job: int | None = None
    tag: str | None = None
    scenario: str | None = None

    @property
    def empty(self) -> bool:
        return not self.runs and self.job is None and self.tag is None and self.scenario is None

    def describe(self) -> str:
        parts = []
        if self.runs:
            parts.append("runs " + ",".join(map(str, self.runs)))
        if self.job is not None:
            parts.append(f"job {self.job}")
        if self.tag is not None:
            parts.append(f"tag {self.tag!r}")
        if self.scenario is not None:
            parts.append(f"scenario {self.scenario}")
        return " and ".join(parts)


def parse_run_ids(text: str | None, field: str = "runs") -> tuple[int, ...]:
    """`1,2,3` (spaces allowed, repeats dropped, order kept) → (1, 2, 3)."""
    if text is None or not text.strip():
        return ()
    ids = []
    for part in text.split(","):
        part = part.strip()
        if not (part.isascii() and part.isdigit() and len(part) <= 19) or not 1 <= int(part) <= MAX_ID:
            raise SpecError(field, text, "allowed: positive run ids separated by commas, e.g. 1,2,3")
        ids.append(int(part))
    return tuple(dict.fromkeys(ids))
