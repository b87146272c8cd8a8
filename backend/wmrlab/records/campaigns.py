"""A stored campaign's record: its spec, state, layout and summary (its sample rows are read apart)."""

from __future__ import annotations

from dataclasses import asdict, dataclass
from datetime import datetime
from typing import Any

from wmrlab.records.job_states import JobStatus


@dataclass(frozen=True)
class CampaignRecord:
    """A stored campaign; `layout` = {labels, controllers, names, grid_names, grid_values} once it started."""

    id: int
    job_id: int | None
    name: str | None
    spec: dict[str, Any]
    content_hash: str
    seed: int | None
    status: JobStatus
    total: int
    done: int
    layout: dict[str, Any] | None
    summary: dict[str, Any] | None
    tuning_id: int | None
    elapsed: float | None
    created_at: datetime
    finished_at: datetime | None

    def as_dict(self) -> dict[str, Any]:
        return asdict(self)

    @property
    def labels(self) -> list[str]:
        """One per controller slot: the layout's once it started, the spec's before."""
        return (self.layout or {}).get("labels") or [c["label"] for c in self.spec.get("controllers", [])]
