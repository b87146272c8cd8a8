"""Tracking metrics of a simulation (interpretation 11), as an immutable record."""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

from wmrlab.core.kernel import M_NAMES


@dataclass(frozen=True)
class Metrics:
    """Metrics over the samples t_k = k·dt.

    rms_ex, rms_ey [m], rms_eth [rad]: RMS of the pose errors (eq. 4.24); rms_epose = √(mean(e_x² + e_y²)).
    itae: trapezoidal ∫ t (|e_x| + |e_y| + |e_θ| + |e_v| + |e_ω|) dt (eq. 4.70, Appendix B1); iae, ise the same
    without t and with squares. peak_epose [m] and peak_epose_time [s]: the largest position error and when.
    settling_time [s]: the first sample time after which e_pose stays within max(2 % of its peak, 1 mm) to the
    end of the run; it equals the horizon when e_pose is outside the band at the end.
    peak_torque [N·m]: max |τ_r|, |τ_l| commanded (after saturation, without the disturbance).
    control_energy [N²·m²·s]: ∫ (τ_r² + τ_l²) dt.
    diverged: the run stopped early at `diverged_at` [s] (non-finite state or position error beyond the
    bound); the other metrics then cover the samples before that time.
    """

    rms_ex: float
    rms_ey: float
    rms_eth: float
    rms_epose: float
    itae: float
    iae: float
    ise: float
    peak_epose: float
    peak_epose_time: float
    settling_time: float
    peak_torque: float
    control_energy: float
    diverged: bool
    diverged_at: float | None
    samples: int

    @classmethod
    def from_vector(cls, m: np.ndarray) -> Metrics:
        values = dict(zip(M_NAMES, (float(v) for v in m)))
        values["diverged"] = bool(values["diverged"])
        values["diverged_at"] = values["diverged_at"] if values["diverged"] else None
        values["samples"] = int(values["samples"])
        return cls(**values)

    def as_dict(self) -> dict:
        return asdict(self)


METRIC_NAMES = tuple(name for name in M_NAMES if name not in ("diverged", "diverged_at", "samples"))
