"""What a reference trajectory is to wmrlab: a frozen dataclass with exact derivatives, and its registry record.

A trajectory type is one module of this package exporting its dataclass and `TRAJECTORY = TrajectoryType(...)`;
the scenario spec's `[trajectory]` tables, `describe`, the runs filter, `/api/trajectories` and the dashboard's
scenario form are derived from the registry (`wmrlab.core.trajectories`).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import ClassVar, Protocol

import numpy as np

from wmrlab.errors import SpecError


class Trajectory(Protocol):
    kind: ClassVar[str]

    def derivatives(self, t: np.ndarray) -> np.ndarray:
        """Array (4, 2, len(t)): [order][x or y][sample], orders 0..3."""

    def as_dict(self) -> dict: ...

    # Optionally, `compiled_derivatives() -> (fill, coefficients)`: a numba function
    # fill(coefficients, spacing, start, count, D) writing the derivatives at t = (start + i)·spacing into
    # D[:, :, i] for i < count, bit for bit what `derivatives` gives (`wmrlab.core.reference_table`).


@dataclass(frozen=True)
class Parameter:
    """One parameter of a trajectory type: a number in `unit` within [minimum, maximum] (`exclusive_minimum`:
    strictly above), or an `expression` in t; `default` None means required. `nonzero`, when set, refuses 0
    with that reason. `label` is the symbol the form shows (default: the name)."""

    name: str
    unit: str
    default: float | str | None
    description: str
    label: str = ""
    minimum: float | None = None
    maximum: float | None = None
    exclusive_minimum: bool = False
    nonzero: str = ""
    kind: str = "number"  # "number" | "expression"
    max_length: int | None = None  # of an expression
    example: str = ""  # of an expression, shown as the form's placeholder


@dataclass(frozen=True)
class TrajectoryType:
    """A registered reference: `type` name, its dataclass, parameters (in the dataclass's field order), the
    equation it follows, the adjective captions use ("eight-shape trajectory") and an optional
    `check(name, value)` that refuses a parameter value by raising (e.g. a formula that does not parse)."""

    name: str
    cls: type
    parameters: tuple[Parameter, ...]
    description: str
    adjective: str = ""
    check: Callable[[str, object], None] | None = None

    def __post_init__(self):
        if getattr(self.cls, "kind", None) != self.name:
            raise SpecError("trajectory.type", self.name, f"{self.cls.__name__}.kind must equal the type name")

    def build(self, values: dict) -> Trajectory:
        return self.cls(**{p.name: values[p.name] for p in self.parameters if p.name in values})

    @property
    def caption_name(self) -> str:
        return self.adjective or self.name
