"""Tracking metrics of a simulation (interpretation 11), as an immutable record."""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np
from scipy.integrate import trapezoid  # np.trapezoid needs numpy 2; wmrlab allows 1.26

from wmrlab.core.kernel import M_NAMES

# Metrics of the realism layers (`realistic_kernel.EXTRA_METRICS`); None for a run without them.
REALISM_METRIC_NAMES = ("peak_current", "peak_voltage", "electrical_energy", "torque_limit_time",
                        "current_limit_time", "voltage_limit_time")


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
    final_epose [m]: the largest e_pose over the last 10 % of the run (the samples with t ≥ 0.9·t_end): how far
    the robot still is from the reference when the run ends (a "lost tracking" run ends far off).
    diverged: the run stopped early at `diverged_at` [s] (non-finite state or position error beyond the
    bound: `divergence_bound` beyond the initial position error); the other metrics then cover the samples
    before that time.
    A run with the realism layers has `MachineMetrics`, these and the layers' own.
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
    final_epose: float
    diverged: bool
    diverged_at: float | None
    samples: int

    @classmethod
    def from_vector(cls, m: np.ndarray) -> Metrics:
        """From the kernel's metric vector (M_NAMES), or the realistic kernel's (M_NAMES + the realism ones:
        then a MachineMetrics)."""
        if len(m) > len(M_NAMES) and cls is Metrics:
            return MachineMetrics.from_vector(m)
        values = dict(zip(M_NAMES + REALISM_METRIC_NAMES, (float(v) for v in m)))
        values["diverged"] = bool(values["diverged"])
        values["diverged_at"] = values["diverged_at"] if values["diverged"] else None
        values["samples"] = int(values["samples"])
        return cls(**values)

    def as_dict(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class MachineMetrics(Metrics):
    """The metrics of a run with the realism layers: peak_current [A] max |i_R|, |i_L|; peak_voltage [V]
    max |u_R|, |u_L|; electrical_energy [J] ∫ (u_R i_R + u_L i_L) dt; torque_limit_time, current_limit_time,
    voltage_limit_time: the fraction of the samples at which that limit clips the command being applied.
    peak_torque and control_energy are then those of the torques at the wheels (N_g k_m i with motors)."""

    peak_current: float = 0.0
    peak_voltage: float = 0.0
    electrical_energy: float = 0.0
    torque_limit_time: float = 0.0
    current_limit_time: float = 0.0
    voltage_limit_time: float = 0.0


METRIC_NAMES = tuple(name for name in M_NAMES if name not in ("diverged", "diverged_at", "samples"))


def metrics_from_series(series: np.ndarray, diverged_at: float | None = None,
                        settling_fraction: float | None = None,
                        settling_floor: float | None = None) -> Metrics:
    """The metrics of `Metrics` recomputed from a sampled series (columns `kernel.CHANNELS`) with numpy.

    Independent of the kernel's running sums: RMS over the rows, trapezoidal integrals over the `t` column,
    the settling band max(fraction · peak e_pose, floor) (defaults from `wmrlab.core.setup`).
    """
    from wmrlab.core.kernel import CHANNELS, TAIL_FRACTION
    from wmrlab.core.setup import SETTLING_FLOOR, SETTLING_FRACTION

    fraction = SETTLING_FRACTION if settling_fraction is None else settling_fraction
    floor = SETTLING_FLOOR if settling_floor is None else settling_floor
    col = {name: series[:, i] for i, name in enumerate(CHANNELS)}
    t = col["t"]
    errors = np.stack([col["e_x"], col["e_y"], col["e_theta"], col["e_v"], col["e_omega"]])
    e_pose = np.hypot(col["e_x"], col["e_y"])
    tau_sq = col["tau_r"] ** 2 + col["tau_l"] ** 2
    peak_index = int(np.argmax(e_pose)) if len(t) else 0
    peak = float(e_pose[peak_index]) if len(t) else 0.0
    outside = np.flatnonzero(e_pose > max(fraction * peak, floor))
    settling = 0.0 if outside.size == 0 else float(t[min(outside[-1] + 1, len(t) - 1)])

    def rms(x: np.ndarray) -> float:
        return float(np.sqrt(np.mean(x**2))) if len(x) else 0.0

    return Metrics(
        rms_ex=rms(col["e_x"]), rms_ey=rms(col["e_y"]), rms_eth=rms(col["e_theta"]), rms_epose=rms(e_pose),
        itae=float(trapezoid(t * np.abs(errors).sum(axis=0), t)),
        iae=float(trapezoid(np.abs(errors).sum(axis=0), t)),
        ise=float(trapezoid((errors**2).sum(axis=0), t)),
        peak_epose=peak, peak_epose_time=float(t[peak_index]) if len(t) else 0.0, settling_time=settling,
        peak_torque=float(np.max(np.abs([col["tau_r"], col["tau_l"]]))) if len(t) else 0.0,
        control_energy=float(trapezoid(tau_sq, t)),
        final_epose=float(e_pose[t >= (1.0 - TAIL_FRACTION) * t[-1] - 1e-12].max()) if len(t) else 0.0,
        diverged=diverged_at is not None, diverged_at=diverged_at, samples=len(t),
    )
