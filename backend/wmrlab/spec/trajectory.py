"""Trajectory specifications: the `[trajectory]` table of a scenario."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator

from wmrlab.core.formula import MAX_LENGTH, derivative_chain
from wmrlab.core.trajectories import Circle, Eight, Formula, Linear
from wmrlab.errors import FormulaError


class _Spec(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True, strict=True)


class LinearSpec(_Spec):
    """Straight line x_r = vx·t, y_r = vy·t [m/s]."""

    type: Literal["linear"] = "linear"
    vx: float = Field(1.0, ge=-50, le=50)
    vy: float = Field(2.0, ge=-50, le=50)

    def build(self):
        return Linear(self.vx, self.vy)


class EightSpec(_Spec):
    """Eight shape x_r = −ax·sin(t/tx), y_r = ay·sin(t/ty) [m, s]."""

    type: Literal["eight"] = "eight"
    ax: float = Field(5.0, ge=-1000, le=1000)
    ay: float = Field(10.0, ge=-1000, le=1000)
    tx: float = Field(5.0, ge=0.01, le=1e4)
    ty: float = Field(10.0, ge=0.01, le=1e4)

    def build(self):
        return Eight(self.ax, self.ay, self.tx, self.ty)


class CircleSpec(_Spec):
    """Circle x_r = R sin(Ωt), y_r = R(1 − cos(Ωt)) [m, rad/s]."""

    type: Literal["circle"] = "circle"
    radius: float = Field(2.0, gt=0, le=1e4)
    omega: float = Field(0.5, ge=-50, le=50)

    @field_validator("omega")
    @classmethod
    def _nonzero(cls, value: float) -> float:
        if value == 0:
            raise ValueError("must not be 0 (the reference would stand still)")
        return value

    def build(self):
        return Circle(self.radius, self.omega)


class FormulaSpec(_Spec):
    """x_r(t), y_r(t) as expressions in t (numbers, t, pi, + - * / **, sin cos tan exp log sqrt ...)."""

    type: Literal["formula"] = "formula"
    x: str = Field(max_length=MAX_LENGTH)
    y: str = Field(max_length=MAX_LENGTH)

    @field_validator("x", "y")
    @classmethod
    def _parses(cls, value: str, info) -> str:
        try:
            derivative_chain(value, field=info.field_name)
        except FormulaError as exc:
            raise ValueError(str(exc).split(": ", 1)[1]) from None
        return value

    def build(self):
        return Formula(self.x, self.y)


TrajectorySpec = Annotated[LinearSpec | EightSpec | CircleSpec | FormulaSpec, Field(discriminator="type")]
