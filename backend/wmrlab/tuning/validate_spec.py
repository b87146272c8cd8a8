"""`[validate]` of a tuning spec: re-simulate the best distinct gain sets the tuning found in another physics
engine, as a check that the ranking found in wmrlab's fast model survives contact physics.

    [validate]
    engine = "mujoco"     # the engine to validate in (the one there is)
    top = 10              # how many of the best distinct gain sets (2 to 50)
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

MAX_VALIDATED = 50


class ValidateSpec(BaseModel):
    """Which engine validates a tuning and how many of its best distinct gain sets."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True, strict=True)

    engine: Literal["mujoco"] = "mujoco"
    top: int = Field(10, ge=2, le=MAX_VALIDATED)
