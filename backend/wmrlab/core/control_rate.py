"""Sampled-data control: the controller at t_k = k·T_s with zero-order hold and a delay of whole samples.

Realism interpretation 1: T_s = 1/rate must be a whole multiple m ≥ 1 of dt (within 1e-9 relative); the
command computed at t_k is applied on [t_{k+delay}, t_{k+delay+1}), zero before the first one arrives.
A scenario that sets a rate and no dt takes `step_for(rate)`: the largest step ≤ the default 1 ms that
divides T_s.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

from wmrlab.errors import SpecError

_RATIO_TOLERANCE = 1e-9
DEFAULT_DT = 0.001  # s, the thesis's step and the scenario's default


def divides(rate: float, dt: float) -> bool:
    """True when T_s = 1/rate is a whole multiple m ≥ 1 of dt (within 1e-9 relative)."""
    ratio = 1.0 / (rate * dt)
    m = round(ratio)
    return m >= 1 and abs(ratio - m) <= _RATIO_TOLERANCE * ratio


def step_for(rate: float, longest: float = DEFAULT_DT) -> float:
    """The largest dt ≤ `longest` [s] that divides T_s = 1/rate [Hz]: `longest` itself when it divides
    (bit for bit), else T_s/m with m = ⌈T_s/longest⌉ (30 Hz → 1/1020 s)."""
    if divides(rate, longest):
        return longest
    ratio = 1.0 / (rate * longest)
    return 1.0 / (rate * math.ceil(ratio * (1 - _RATIO_TOLERANCE)))


def nearest_steps(rate: float, dt: float) -> tuple[float, ...]:
    """The steps that divide T_s = 1/rate next to dt, the nearest first: T_s/m for the whole m just below and
    above T_s/dt."""
    ratio = 1.0 / (rate * dt)
    low = max(1, math.floor(ratio))
    return tuple(sorted((1.0 / (rate * m) for m in {low, low + 1}), key=lambda step: abs(step - dt)))


@dataclass(frozen=True)
class SampledControl:
    """rate [Hz] of the controller (None: continuous, the thesis), delay [samples] of its command."""

    rate: float | None = None
    delay: int = 0

    def __post_init__(self):
        if self.rate is not None and not self.rate > 0:
            raise SpecError("control.rate", self.rate, "allowed: a rate > 0 Hz, or none for continuous control")
        if isinstance(self.delay, bool) or not isinstance(self.delay, int) or self.delay < 0:
            raise SpecError("control.delay", self.delay, "allowed: a whole number of samples >= 0")
        if self.rate is None and self.delay:
            raise SpecError("control.delay", self.delay, "a delay needs a controller rate (control.rate)")

    @property
    def sampled(self) -> bool:
        return self.rate is not None

    @property
    def period(self) -> float:
        """T_s [s]."""
        return 1.0 / self.rate

    def steps_per_sample(self, dt: float) -> int:
        """m = T_s/dt, or SpecError when it is not a whole number ≥ 1."""
        ratio = 1.0 / (self.rate * dt)
        m = round(ratio)
        if m < 1 or abs(ratio - m) > _RATIO_TOLERANCE * ratio:
            nearest = [1.0 / (k * dt) for k in (max(1, int(ratio)), max(1, int(ratio)) + 1)]
            raise SpecError("control.rate", self.rate,
                            f"1/rate must be a whole multiple of dt = {dt:g} s; e.g. "
                            f"{nearest[0]:g} or {nearest[1]:g} Hz")
        return m

    def as_dict(self) -> dict:
        return asdict(self)


CONTINUOUS = SampledControl()
