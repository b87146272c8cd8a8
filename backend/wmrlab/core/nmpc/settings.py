"""The NMPC's settings: its horizon, the number of control intervals in it and the weights of its cost."""

from __future__ import annotations

from dataclasses import dataclass

from wmrlab.errors import SpecError


@dataclass(frozen=True)
class NmpcSettings:
    """Settings of the NMPC (the controller's gains; tunable like any other gains).

    Attributes
    ----------
    horizon : float
        Prediction horizon [s].
    steps : int
        Control intervals in the horizon (torques piecewise constant on each).
    w_pose : float
        Weight on |p − p_r|² [1/m²].
    w_heading : float
        Weight on 2 (1 − cos(θ − θ_r)), ≈ (θ − θ_r)² [1/rad²].
    w_velocity : float
        Weight on (v − v_r)² + (ω − ω_r)² [s²/m²].
    w_torque : float
        Weight on (τ_r² + τ_l²)/τ_max².
    """

    horizon: float = 0.6
    steps: int = 15
    w_pose: float = 100.0
    w_heading: float = 10.0
    w_velocity: float = 1.0
    w_torque: float = 0.01

    def __post_init__(self):
        if not (self.horizon > 0.0 and self.horizon < float("inf")):
            raise SpecError("gains.horizon", self.horizon, "allowed: a finite number of seconds > 0")
        if not (1 <= self.steps <= 200):
            raise SpecError("gains.steps", self.steps, "allowed: a whole number of intervals from 1 to 200")
        for name in ("w_pose", "w_heading", "w_velocity", "w_torque"):
            value = getattr(self, name)
            if not (value >= 0.0 and value < float("inf")):
                raise SpecError(f"gains.{name}", value, "allowed: a finite number >= 0")

    @property
    def interval(self) -> float:
        """The length of one control interval [s]."""
        return self.horizon / self.steps
