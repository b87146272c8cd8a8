"""Tagging many runs at once: tags added to and removed from every run named, in one transaction."""

from __future__ import annotations

from collections.abc import Sequence

from sqlalchemy import select
from sqlalchemy.orm import selectinload

from wmrlab.db.engine import Database
from wmrlab.db.errors import ConflictError, NotFoundError
from wmrlab.db.models import Run, RunTag

MAX_TAGS_PER_RUN = 20


def retag(db: Database, run_ids: Sequence[int], add: Sequence[str] = (), remove: Sequence[str] = ()) -> int:
    """Give every run in `run_ids` the tags `add` (after its own, in order) and take `remove` away; answers how
    many runs changed. Nothing changes when one id is missing (NotFoundError on field `ids`) or a run would
    carry more than MAX_TAGS_PER_RUN tags (ConflictError)."""
    dropped = set(remove)
    changed = 0
    with db.write() as session:
        runs = {r.id: r for r in session.scalars(select(Run).where(Run.id.in_(list(run_ids)))
                                                 .options(selectinload(Run.tag_rows)))}
        for run_id in run_ids:
            run = runs.get(run_id)
            if run is None:
                raise NotFoundError("run", run_id, field="ids")
            before = run.tags
            after = list(dict.fromkeys(t for t in [*before, *add] if t not in dropped))
            if len(after) > MAX_TAGS_PER_RUN:
                raise ConflictError(f"run {run_id} would carry {len(after)} tags; "
                                    f"at most {MAX_TAGS_PER_RUN} are allowed")
            if after == before:
                continue
            changed += 1
            for row in list(run.tag_rows):
                if row.tag not in after:
                    run.tag_rows.remove(row)
            session.flush()
            kept = {row.tag: row for row in run.tag_rows}
            for position, tag in enumerate(after):
                if tag in kept:
                    kept[tag].position = position
                else:
                    run.tag_rows.append(RunTag(tag=tag, position=position))
        session.flush()
    return changed

