"""A run as the reports compare it: its controller, metrics, scenario and gains, from a stored run's record or
from numbers computed elsewhere (the thesis's tables). Tables, differences and figure labels all take it."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Literal

from wmrlab.core.gains import CONTROLLER_LABELS
from wmrlab.records.runs import RunRecord

LabelBy = Literal["auto", "controller", "name"]


@dataclass(frozen=True)
class ComparedRun:
    """What a comparison needs of a run. `scenario` is the normalised scenario dict (captions, differences);
    `scenario_key` groups runs of one situation (same scenario whatever the controller and gains)."""

    id: int | None
    controller: str
    metrics: Mapping[str, float | None] = field(default_factory=dict)
    name: str | None = None
    scenario: Mapping | None = None
    scenario_key: str | None = None
    gains: Mapping[str, float] = field(default_factory=dict)
    diverged_at: float | None = None
    tuning_id: int | None = None

    @classmethod
    def of(cls, record: RunRecord) -> ComparedRun:
        """A stored run's record, as the db layer hands it out."""
        return cls(id=record.id, controller=record.controller, metrics=dict(record.metrics), name=record.name,
                   scenario=record.scenario, scenario_key=record.scenario_hash, gains=dict(record.gains),
                   diverged_at=record.diverged_at if record.diverged else None, tuning_id=record.tuning_id)

    def default_label(self, label_by: LabelBy = "auto") -> str:
        controller = CONTROLLER_LABELS.get(self.controller, self.controller)
        if label_by == "controller" or (label_by == "auto" and not self.name):
            return controller
        return self.name or controller
