"""/api/identifications: a robot's parameters identified from an uploaded log (`wmrlab.identification`), as
stored (`wmrlab.db.repositories.identifications`)."""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, Field

from wmrlab.api.schemas.records import record_fields
from wmrlab.records.identifications import IdentificationRecord


class EstimatePublic(BaseModel):
    name: str
    meaning: str
    value: float | None
    low: float | None = Field(description="The confidence interval's ends; null when not identified")
    high: float | None
    unit: str
    identified: bool
    note: str = Field(description="Why the log does not determine it, when it does not")


_HELDOUT = ("RMS of v, ω, pose and heading over the held-out end of the log, of the identified robot and of "
            "the base")
_LABELS = record_fields(IdentificationRecord, include=("id", "name", "base", "source", "created_at"),
                        descriptions={"base": "The base robot preset",
                                      "source": "The log file's name as uploaded (a label)"})


class IdentificationBrief(_LABELS):
    """An identification as the index lists it: its labels, estimates and held-out prediction."""

    estimates: list[EstimatePublic]
    heldout: dict[str, Any] = Field(description=_HELDOUT)

    @classmethod
    def of(cls, record: IdentificationRecord) -> IdentificationBrief:
        return cls(id=record.id, name=record.name, base=record.base, source=record.source,
                   created_at=record.created_at, estimates=record.result["estimates"],
                   heldout=record.result["heldout"])


class IdentificationPage(BaseModel):
    items: list[IdentificationBrief]
    total: int
    limit: int
    offset: int


class IdentificationPublic(IdentificationBrief):
    """A stored identification: the estimates with their intervals, what the log cannot give, the identified
    `[robot]` table (use it as a scenario's `robot`), the fit's and the held-out prediction's figures, the
    robot file's text and the residual plot. The log's bytes are not stored."""

    robot: dict[str, Any] = Field(description="The identified robot as a scenario's [robot] table")
    notes: list[str]
    refinement: dict[str, Any]
    fit: dict[str, Any]
    log: dict[str, Any] = Field(description="The log's summary: duration, rate, samples, gaps, outliers")
    confidence: float
    motors: dict[str, Any] | None = None
    robot_file: str = Field(description="The robot file `wmrlab identify -o` writes (TOML, with comments)")
    residual_figure: dict[str, Any] = Field(
        default_factory=dict,
        description="Plotly figure JSON: the identified robot simulated minus the logged v and ω over time, "
                    "the held-out end marked")

    @classmethod
    def of(cls, record: IdentificationRecord,
           residual_figure: dict[str, Any] | None = None) -> IdentificationPublic:
        return cls(**{**record.result, "id": record.id, "name": record.name, "base": record.base,
                      "source": record.source, "created_at": record.created_at,
                      "robot_file": record.robot_file, "residual_figure": residual_figure or {}})
