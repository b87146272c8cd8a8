"""GET /api/runs/{id}/verdicts: why a run failed, in words (wmrlab.scenario.verdicts, as `wmrlab simulate`
prints them)."""

from __future__ import annotations

from pydantic import BaseModel, Field


class VerdictLine(BaseModel):
    kind: str = Field(description="The rule: diverged, lost_tracking, torque, torque_limit_time, "
                                  "current_limit_time, voltage_limit_time, top_speed, sample_rate or "
                                  "derivative_filter")
    text: str = Field(description="The verdict in words, with its numbers")


class RunVerdicts(BaseModel):
    run_id: int
    verdicts: list[VerdictLine] = Field(description="Most serious first; empty when nothing is wrong")
