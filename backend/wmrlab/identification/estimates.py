"""One identified parameter: its value, confidence interval, unit and whether the log determined it."""

from __future__ import annotations

from dataclasses import dataclass

# the parameters the wheel torques determine, in the order of the fit's vector
PARAMETERS = ("effective_mass", "yaw_inertia", "coulomb", "viscous")
UNITS = {"effective_mass": "kg", "yaw_inertia": "kg·m²", "coulomb": "N·m", "viscous": "N·m·s/rad",
         # the wheel motors' (`motor_constants`)
         "torque_per_amp": "N·m/A", "resistance": "Ω", "inductance": "H", "back_emf_per_speed": "V·s/rad"}
MEANING = {"effective_mass": "m_t + 2 J_w/r²", "yaw_inertia": "I − m_t d² + 2 J_w L²/r²",
           "coulomb": "wheel_friction[0], c", "viscous": "wheel_friction[1], b",
           "torque_per_amp": "N_g k_m", "resistance": "R_a", "inductance": "L_a",
           "back_emf_per_speed": "k_b N_g"}
CONFIDENCE = 0.95


@dataclass(frozen=True)
class Estimate:
    """`value` with its `CONFIDENCE` interval [low, high]; `identified` False when the log cannot determine it
    (then `value` is the base preset's and `note` says why)."""

    name: str
    value: float
    low: float | None
    high: float | None
    identified: bool = True
    note: str = ""

    @property
    def unit(self) -> str:
        return UNITS[self.name]

    def contains(self, value: float) -> bool:
        return self.low is not None and self.low <= value <= self.high

    def as_dict(self) -> dict:
        return {"name": self.name, "meaning": MEANING[self.name], "value": self.value, "low": self.low,
                "high": self.high, "unit": self.unit, "identified": self.identified, "note": self.note}
