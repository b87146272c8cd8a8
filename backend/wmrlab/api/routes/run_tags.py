"""POST /api/runs/tags: tag many runs at once (write scope), in one transaction."""

from __future__ import annotations

from fastapi import APIRouter

from wmrlab.api.deps import ServicesDep
from wmrlab.api.schemas.common import ERRORS
from wmrlab.api.schemas.run_tags import RunTagsChanged, RunTagsUpdate
from wmrlab.db.repositories.run_tags import retag

router = APIRouter(prefix="/api/runs", tags=["runs"])


@router.post("/tags", response_model=RunTagsChanged, responses={k: ERRORS[k] for k in (404, 409, 422)})
def tag_runs(services: ServicesDep, body: RunTagsUpdate) -> RunTagsChanged:
    """Add `add` to and take `remove` from every run in `ids`: all of them or none (404 names the first id not
    stored, 409 a run that would carry more than 20 tags)."""
    ids = list(dict.fromkeys(body.ids))
    return RunTagsChanged(runs=len(ids), changed=retag(services.db, ids, body.add, body.remove))
