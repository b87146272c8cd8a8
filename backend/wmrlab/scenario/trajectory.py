"""Trajectory specifications: the `[trajectory]` table of a scenario, one model per registered trajectory type.

Each model (`LinearSpec`, `EightSpec`, ...) is made from its `TrajectoryType` in `wmrlab.core.trajectories`:
a `type` tag, one field per parameter with its default and bounds, the type's own check. `TrajectorySpec` is
the union of them, told apart by `type`.
"""

from __future__ import annotations

from typing import Annotated, Literal, Union

from pydantic import BaseModel, ConfigDict, Field, create_model, field_validator

from wmrlab.core import trajectories
from wmrlab.core.trajectories import Parameter, TrajectoryType
from wmrlab.errors import FormulaError


class _Spec(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True, strict=True)


def _field(parameter: Parameter):
    if parameter.kind == "expression":
        return str, Field(max_length=parameter.max_length) if parameter.default is None else \
            Field(parameter.default, max_length=parameter.max_length)
    bounds = {}
    if parameter.minimum is not None:
        bounds["gt" if parameter.exclusive_minimum else "ge"] = parameter.minimum
    if parameter.maximum is not None:
        bounds["le"] = parameter.maximum
    return float, Field(parameter.default, **bounds) if parameter.default is not None else Field(**bounds)


def _nonzero(reason: str):
    def check(cls, value: float) -> float:
        if value == 0:
            raise ValueError(f"must not be 0 ({reason})")
        return value

    return check


def _checked(kind: TrajectoryType):
    def check(cls, value, info):
        try:
            kind.check(info.field_name, value)
        except FormulaError as exc:
            raise ValueError(str(exc).split(": ", 1)[1]) from None
        return value

    return check


def _build(self):
    return trajectories.get(self.type).build({name: getattr(self, name) for name in type(self).model_fields
                                              if name != "type"})


def spec_model(kind: TrajectoryType) -> type[BaseModel]:
    """The pydantic model of one trajectory type's table."""
    validators = {f"_nonzero_{p.name}": field_validator(p.name)(_nonzero(p.nonzero))
                  for p in kind.parameters if p.nonzero}
    expressions = [p.name for p in kind.parameters if p.kind == "expression"]
    if kind.check is not None and expressions:
        validators["_check"] = field_validator(*expressions)(_checked(kind))
    fields = {"type": (Literal[kind.name], kind.name)} | {p.name: _field(p) for p in kind.parameters}
    model = create_model(f"{kind.cls.__name__}Spec", __base__=_Spec, __doc__=f"{kind.description}.",
                         __validators__=validators, __module__=__name__, **fields)
    model.build = _build
    return model


SPECS: dict[str, type[BaseModel]] = {kind.name: spec_model(kind) for kind in trajectories.all()}
TrajectorySpec = Annotated[Union[tuple(SPECS.values())], Field(discriminator="type")]  # noqa: UP007


def default_trajectory() -> BaseModel:
    """The first registered type with its defaults (the thesis's straight line)."""
    return next(iter(SPECS.values()))()
