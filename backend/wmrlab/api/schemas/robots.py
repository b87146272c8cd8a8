"""GET /api/robots: the robot presets (`robot = "name"` in a scenario) and what `as_built = true` adds."""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, Field

from wmrlab.scenario.as_built import as_built_tables, as_built_words
from wmrlab.scenario.robots import RobotPreset


class RobotPresetPublic(BaseModel):
    name: str
    label: str
    robot: dict[str, Any] = Field(description="The body: Table 3.1's quantities and the torque limit")
    motor: dict[str, Any] = Field(description="Its DC motor per wheel (the dc_motor actuator's defaults)")
    control_rate: float | None = Field(description="Its own controller rate [Hz]; null: not applicable")
    encoder_ticks: int | None = Field(description="Its encoders' ticks per wheel revolution")
    max_speed: float | None = Field(description="Its published top speed [m/s]")
    source: str
    as_built: dict[str, dict[str, Any]] = Field(description="The [actuator], [control] and [sensors] tables "
                                                            "that as_built = true adds")
    as_built_words: str = Field(description="The same in words")

    @classmethod
    def of(cls, preset: RobotPreset) -> RobotPresetPublic:
        return cls(name=preset.name, label=preset.label, robot=preset.robot.as_dict(),
                   motor=preset.motor.as_dict(), control_rate=preset.control_rate, encoder_ticks=preset.encoder_ticks,
                   max_speed=preset.max_speed, source=preset.source, as_built=as_built_tables(preset),
                   as_built_words=as_built_words(preset))
