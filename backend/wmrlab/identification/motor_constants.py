"""The wheel motors' constants from a log with their currents (and voltages), in wmrlab's DC motor
(`wmrlab.core.motor`): per wheel j, with K_t = N_g k_m and K_e = k_b N_g,

    τ_j = K_t i_j,   L_a di_j/dt = u_j − R_a i_j − K_e φ̇_j.

Both are fitted by least squares on integrals over the windows of `regression` (one sample apart, both wheels
pooled, Simpson's rule), so that no current is differentiated:

    ∫τ_j dt = K_t ∫i_j dt,   Δi_j = (∫u_j dt − R_a ∫i_j dt − K_e ∫φ̇_j dt) / L_a.

The current's changes Δi are the data of the second (noise in them does not bias the fit): it is linear in
(1/L_a, R_a/L_a, K_e/L_a), whose covariance gives the intervals of L_a, R_a and K_e (delta method). The
integrals u ≈ R_a i + K_e φ̇ nearly cancel in it, so that even the little noise left in the integrated
regressors pulls 1/L_a down: the normal equations are corrected for it, with each channel's noise read off its
second differences (on noisy logs of known truth L_a's interval held the truth in 33 of 40 draws uncorrected,
40 of 40 corrected; R_a's and K_e's in 37 or 38 of 40 either way).

A log whose sample period is longer than the electrical time constant L_a/R_a does not resolve the current's
transients (on a noise-free log of known truth at 100 Hz, L_a/R_a = 1.7 ms, L_a came out twice its value,
outside its interval), and one that leaves L_a's interval wider than ±50 % says little of it: then L_a stays
at the base motor's and ∫u − L_a Δi = R_a ∫i + K_e ∫φ̇ gives R_a and K_e. The log holds only the products
with the gear ratio: N_g stays at the base motor's, k_m = K_t/N_g and k_b = K_e/N_g; so do the voltage and
current limits.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np
from scipy import stats

from wmrlab.core.motor import Actuator
from wmrlab.identification.estimates import CONFIDENCE, Estimate
from wmrlab.identification.motion import Motion
from wmrlab.identification.regression import MAX_CONDITION, window_integrals, windows
from wmrlab.logs import LogSeries

MIN_WINDOWS = 8
MAX_RELATIVE_HALF_WIDTH = 0.5  # of L_a's interval: wider, the log says too little of L_a


@dataclass(frozen=True)
class MotorConstants:
    """The estimates, the identified DC motor (gear ratio and limits the base motor's), the base motor, what
    the log cannot give, and the fits' figures."""

    estimates: list[Estimate]
    motor: Actuator
    base: Actuator
    notes: list[str] = field(default_factory=list)
    fit: dict = field(default_factory=dict)

    def estimate(self, name: str) -> Estimate:
        return next(e for e in self.estimates if e.name == name)

    def as_dict(self) -> dict:
        return {"estimates": [e.as_dict() for e in self.estimates], "motor": self.motor.as_dict(),
                "base": self.base.as_dict(), "notes": self.notes, "fit": self.fit, "confidence": CONFIDENCE}


@dataclass(frozen=True)
class _Solved:
    values: np.ndarray
    covariance: np.ndarray
    dof: int
    rms: float


def _least_squares(X: np.ndarray, y: np.ndarray, noise: np.ndarray | None = None) -> _Solved:
    """y = X θ; with `noise`, the variance of each column's measurement noise, corrected for it (XᵀX − n diag
    of it, when that stays positive definite): the noise in a regressor pulls its coefficient towards zero."""
    normal = X.T @ X
    if noise is not None:
        corrected = normal - y.size * np.diag(noise)
        if np.linalg.eigvalsh(corrected)[0] > 0:
            normal = corrected
    inverse = np.linalg.pinv(normal)
    values = inverse @ (X.T @ y)
    residuals = y - X @ values
    dof = max(y.size - X.shape[1], 1)
    return _Solved(values, float(residuals @ residuals) / dof * inverse, dof,
                   float(np.sqrt(np.mean(residuals**2))))


def _integral_noise(arrays: list[np.ndarray], dt: float, width: int) -> float:
    """The variance that white measurement noise in the sampled `arrays` gives a window integral (Simpson's
    rule over `width` intervals); the noise's variance from the arrays' second differences, var(Δ²ε) = 6σ²
    (robustly: the median absolute deviation, which a smooth signal does not move)."""
    second = np.concatenate([np.diff(a, 2) for a in arrays])
    second = second[np.isfinite(second)]
    if second.size == 0:
        return 0.0
    sigma = 1.4826 * float(np.median(np.abs(second - np.median(second)))) / np.sqrt(6.0)
    weights = np.ones(width + 1)
    weights[1:-1:2], weights[2:-1:2] = 4.0, 2.0
    return sigma**2 * (dt / 3.0) ** 2 * float(weights @ weights)


def _estimate(name: str, value: float, variance: float, dof: int) -> Estimate:
    half = stats.t.ppf(0.5 + CONFIDENCE / 2, dof) * float(np.sqrt(max(variance, 0.0)))
    return Estimate(name, float(value), float(value - half), float(value + half))


def _kept(name: str, value: float, why: str) -> Estimate:
    return Estimate(name, float(value), None, None, False, f"{why}; kept at the base motor's value")


def _base_values(base: Actuator) -> dict[str, float]:
    return {"torque_per_amp": base.gear_ratio * base.torque_constant, "resistance": base.resistance,
            "inductance": base.inductance, "back_emf_per_speed": base.back_emf_constant * base.gear_ratio}


def _windowed(m: Motion, series: LogSeries, names: tuple[str, ...]):
    """The windows over the samples where the motion and the channels `names` are all known, the integral
    over them of a sampled array, and the variance its measurement noise gives such an integral."""
    valid = m.valid.copy()
    for name in names:
        valid &= np.isfinite(series.channels[name])
    bounds = windows(replace(m, valid=valid))

    def integral(values: np.ndarray) -> np.ndarray:
        return window_integrals(np.nan_to_num(values), m.dt, bounds)

    def noise(*arrays: np.ndarray) -> float:
        return _integral_noise([a[valid] for a in arrays], m.dt, int(bounds[0, 1] - bounds[0, 0])) \
            if len(bounds) else 0.0

    return bounds, integral, noise


def _torque_fit(m: Motion, series: LogSeries, base: Actuator) -> tuple[Estimate, dict]:
    ch = series.channels
    bounds, integral, noise = _windowed(m, series, ("i_r", "i_l"))
    K = _base_values(base)["torque_per_amp"]
    x = np.concatenate([integral(ch["i_r"]), integral(ch["i_l"])])
    if len(bounds) < MIN_WINDOWS or not np.any(x):
        why = f"{len(bounds)} windows of currents with torques" if np.any(x) else "the currents are zero"
        return _kept("torque_per_amp", K, why), {"windows": len(bounds)}
    y = np.concatenate([integral(m.tau_r), integral(m.tau_l)])
    solved = _least_squares(x[:, None], y, np.array([noise(ch["i_r"], ch["i_l"])]))
    estimate = _estimate("torque_per_amp", solved.values[0], solved.covariance[0, 0], solved.dof)
    return estimate, {"windows": len(bounds), "rms": solved.rms}


def _armature_fit(m: Motion, series: LogSeries, base: Actuator) -> tuple[list[Estimate], dict]:
    """R_a, L_a and K_e, or the base's with why (see the module's docstring)."""
    ch = series.channels
    base_values = {k: v for k, v in _base_values(base).items() if k != "torque_per_amp"}

    def all_kept(why: str, figures: dict) -> tuple[list[Estimate], dict]:
        return [_kept(name, value, why) for name, value in base_values.items()], figures

    if not series.has("u_r", "u_l"):
        return all_kept("the log has no motor voltages (u_r, u_l)", {})
    bounds, integral, noise = _windowed(m, series, ("i_r", "i_l", "u_r", "u_l"))
    if len(bounds) < MIN_WINDOWS:
        return all_kept(f"{len(bounds)} windows of currents with voltages", {"windows": len(bounds)})
    u, i, speed, di = ([] for _ in range(4))
    for wheel, wheel_speed in (("r", m.speed_r), ("l", m.speed_l)):
        current = ch[f"i_{wheel}"]
        u.append(integral(ch[f"u_{wheel}"]))
        i.append(integral(current))
        speed.append(integral(wheel_speed))
        di.append(current[bounds[:, 1]] - current[bounds[:, 0]])
    u, i, speed, di = (np.concatenate(a) for a in (u, i, speed, di))
    X = np.column_stack([u, -i, -speed])
    norms = np.linalg.norm(X, axis=0)
    figures = {"windows": len(bounds), "sample_period": m.dt}
    if (norms == 0).any() or np.linalg.cond(X / norms) > MAX_CONDITION:
        return all_kept("the log does not separate R_a from k_b N_g (its currents and wheel speeds move "
                        "together)", figures)
    variances = np.array([noise(ch["u_r"], ch["u_l"]), noise(ch["i_r"], ch["i_l"]),
                          noise(m.speed_r, m.speed_l)])
    solved = _least_squares(X, di, variances)
    a, b, c = solved.values
    if a > 0:
        # (L, R, K_e) = (1/a, b/a, c/a) and their covariance by the delta method
        jacobian = np.array([[-1 / a**2, 0, 0], [-b / a**2, 1 / a, 0], [-c / a**2, 0, 1 / a]])
        covariance = jacobian @ solved.covariance @ jacobian.T
        L, R, K = 1 / a, b / a, c / a
        estimates = [_estimate(name, value, covariance[k, k], solved.dof)
                     for k, (name, value) in enumerate((("inductance", L), ("resistance", R),
                                                        ("back_emf_per_speed", K)))]
        inductance = estimates[0]
        if R <= 0:
            why = f"the fit gave R_a = {R:.4g} Ω with it"
        elif m.dt > L / R:
            why = (f"the log's sample period {m.dt * 1e3:.3g} ms does not resolve L_a/R_a "
                   f"({L / R * 1e3:.3g} ms by this fit)")
        elif inductance.high - inductance.low > 2 * MAX_RELATIVE_HALF_WIDTH * L:
            why = (f"its interval [{inductance.low:.3g}, {inductance.high:.3g}] H is wider than "
                   f"±{MAX_RELATIVE_HALF_WIDTH:.0%}")
        else:
            return [estimates[1], inductance, estimates[2]], {**figures, "rms_di": solved.rms}
    else:
        why = "the log's current changes do not show it"
    # L_a at the base's: ∫u − L_a Δi = R_a ∫i + K_e ∫φ̇
    held = _least_squares(np.column_stack([i, speed]), u - base.inductance * di, variances[1:])
    return ([_estimate("resistance", held.values[0], held.covariance[0, 0], held.dof),
             _kept("inductance", base.inductance, why),
             _estimate("back_emf_per_speed", held.values[1], held.covariance[1, 1], held.dof)],
            {**figures, "rms_voltage_integral": held.rms})


def identify_motors(series: LogSeries, m: Motion, base: Actuator) -> MotorConstants | None:
    """The motors' constants of a log with the currents `i_r`, `i_l` (and for R_a, L_a, k_b the voltages
    `u_r`, `u_l`), None without currents. `m`: the log's motion (`motion`); `base`: the motor whose gear
    ratio and limits are kept, and whose values stand for what the log does not determine."""
    if not series.has("i_r", "i_l"):
        return None
    base = base if base.is_motor else replace(base, type="dc_motor")
    torque, torque_figures = _torque_fit(m, series, base)
    armature, armature_figures = _armature_fit(m, series, base)
    estimates = [torque, *armature]
    for k, e in enumerate(estimates):
        if e.identified and not e.value > 0:
            estimates[k] = _kept(e.name, _base_values(base)[e.name],
                                 f"the fit gave {e.value:.4g} {e.unit}, not a positive value")
    value = {e.name: e.value for e in estimates}
    gear = base.gear_ratio
    motor = replace(base, resistance=value["resistance"], inductance=value["inductance"],
                    torque_constant=value["torque_per_amp"] / gear,
                    back_emf_constant=value["back_emf_per_speed"] / gear)
    peaks = {name: float(np.nanmax(np.abs(series.channels[name]))) for name in ("i_r", "i_l", "u_r", "u_l")
             if name in series.channels}
    notes = [f"gear_ratio: the log gives only N_g k_m and k_b N_g; N_g stays at the base motor's {gear:g}, "
             "torque_constant = N_g k_m / N_g and back_emf_constant = k_b N_g / N_g",
             f"voltage_limit {base.voltage_limit:g} V and current_limit {base.current_limit:g} A: the base "
             f"motor's (the log reaches |i| {max(peaks['i_r'], peaks['i_l']):.4g} A"
             + (f", |u| {max(peaks['u_r'], peaks['u_l']):.4g} V)" if "u_r" in peaks else ")")]
    return MotorConstants(estimates, motor, base, notes,
                          {"torque": torque_figures, "armature": armature_figures, "peaks": peaks})
