"""POST /api/identifications: a robot's parameters identified from an uploaded log
(`wmrlab.identification`)."""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, Field

from wmrlab.identification import Identification, preset_text


class EstimatePublic(BaseModel):
    name: str
    meaning: str
    value: float
    low: float | None = Field(description="The confidence interval's ends; null when not identified")
    high: float | None
    unit: str
    identified: bool
    note: str = Field(description="Why the log does not determine it, when it does not")


class IdentificationPublic(BaseModel):
    """The estimates with their intervals, what the log cannot give, the identified `[robot]` table (use it as
    a scenario's `robot`), the fit's and the held-out prediction's figures, and the robot file's text."""

    source: str
    base: str
    robot: dict[str, Any] = Field(description="The identified robot as a scenario's [robot] table")
    estimates: list[EstimatePublic]
    notes: list[str]
    refinement: dict[str, Any]
    fit: dict[str, Any]
    heldout: dict[str, Any] = Field(description="RMS of v, ω, pose and heading over the held-out end of the "
                                                "log, of the identified robot and of the base")
    log: dict[str, Any]
    confidence: float
    robot_file: str = Field(description="The robot file `wmrlab identify -o` writes (TOML, with comments)")
    residual_figure: dict[str, Any] = Field(
        default_factory=dict,
        description="Plotly figure JSON: the identified robot simulated minus the logged v and ω over time, "
                    "the held-out end marked")

    @classmethod
    def of(cls, result: Identification) -> IdentificationPublic:
        data = result.as_dict()
        data["robot"]["wheel_friction"] = list(data["robot"]["wheel_friction"])
        return cls(**data, robot_file=preset_text(result))
