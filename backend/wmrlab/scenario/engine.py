"""The `[plant]` fields that choose the physics engine simulating the robot, and what it needs:

```toml
[plant]
engine = "mujoco"          # "wmrlab" (default): wmrlab's own equations
model = "tb3.xml"          # MJCF; default: generated from the robot ([robot] and [plant])
base = "base"              # the chassis body (default: the wheels' parent)
wheels = ["wheel_right", "wheel_left"]   # the driven hinge joints, right then left
wheel_signs = [1, -1]      # the joint direction that drives forward (default: found from the model)
timestep = 0.001           # MuJoCo's step (default: the scenario's dt)
friction = 1.0             # wheel–ground sliding friction of a generated model
```

`model` is MJCF text, self-contained (no `<include>`, no files read from the disk), at most
`mjcf.MAX_MODEL_BYTES`. In a scenario file it may name a file instead, read by the command line relative to
the scenario file (`inline_model_file`); the REST API takes the text only. A scenario without these fields is
normalised and hashed exactly as before they existed.
"""

from __future__ import annotations

from pathlib import Path
from typing import Literal

from pydantic import BaseModel, Field, field_validator, model_validator

from wmrlab.core.engines.mjcf import MAX_MODEL_BYTES, check_self_contained
from wmrlab.core.engines.spec import PlantEngine
from wmrlab.errors import SpecError
from wmrlab.scenario.errors import field_error

_NAME = Field(None, min_length=1, max_length=100, pattern=r"^[A-Za-z0-9_.:\-/ ]+$")


class PlantEngineFields(BaseModel):
    """The engine fields of `[plant]` (see the module's docstring); all None by default."""

    engine: Literal["wmrlab", "mujoco"] | None = None
    model: str | None = Field(None, max_length=MAX_MODEL_BYTES)
    base: str | None = _NAME
    wheels: tuple[str, str] | None = None
    wheel_signs: tuple[Literal[1, -1], Literal[1, -1]] | None = None
    timestep: float | None = Field(None, gt=0, le=0.1)
    friction: float | None = Field(None, ge=0, le=10)

    @field_validator("model")
    @classmethod
    def _self_contained(cls, value):
        if value is None:
            return value
        if not value.lstrip().startswith("<"):
            raise ValueError("allowed: MJCF text; a file is named only in a scenario file read by the "
                             "command line (relative to that file)")
        try:
            check_self_contained(value, "plant.model")
        except SpecError as exc:
            raise ValueError(f"{exc.allowed} (at {exc.value})") from None
        return value

    @field_validator("wheels", mode="before")
    @classmethod
    def _wheel_pair(cls, value):
        if value is not None and (not isinstance(value, (list, tuple)) or len(value) != 2
                                  or not all(isinstance(v, str) and 0 < len(v) <= 100 for v in value)
                                  or value[0] == value[1]):
            raise ValueError("allowed: two different joint names [right, left]")
        return tuple(value) if value is not None else value

    @model_validator(mode="after")
    def _needs_an_engine(self):
        if self.engine != "mujoco":
            for name in ENGINE_FIELDS[1:]:
                if getattr(self, name) is not None:
                    raise field_error(name, getattr(self, name),
                                      'a field of the MuJoCo plant: set engine = "mujoco"')
        return self

    def engine_fields(self) -> dict:
        """The engine fields that are set (empty for wmrlab's own equations), JSON-ready."""
        out = {}
        for name in ENGINE_FIELDS:
            value = getattr(self, name)
            if value is not None:
                out[name] = list(value) if isinstance(value, tuple) else value
        return out

    def engine_setup(self, dt: float) -> PlantEngine | None:
        """The core's PlantEngine (None for wmrlab's own equations); SpecError (field `plant.…`) when the
        timestep does not divide dt."""
        if self.engine != "mujoco":
            return None
        values = {name: getattr(self, name) for name in ENGINE_FIELDS[1:] if getattr(self, name) is not None}
        engine = PlantEngine(name="mujoco", **values)
        engine.steps_per_sample(dt)
        return engine


ENGINE_FIELDS = tuple(PlantEngineFields.model_fields)  # engine first


def inline_model_file(data: dict, directory: Path) -> dict:
    """A scenario document whose `plant.model` names a file: the file's text put in its place (read relative
    to `directory`, the scenario file's). SpecError (field `plant.model`) when it cannot be read."""
    plant = data.get("plant")
    model = plant.get("model") if isinstance(plant, dict) else None
    if not isinstance(model, str) or model.lstrip().startswith("<"):
        return data
    path = (directory / model).expanduser()
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise SpecError("plant.model", model, f"an MJCF file relative to the scenario file; {path} cannot be "
                                              f"read ({getattr(exc, 'strerror', None) or exc})") from None
    return {**data, "plant": {**plant, "model": text}}
