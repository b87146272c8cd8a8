"""Least squares on the equations of motion, integrated over short windows so that no velocity is
differentiated: over a window [t_a, t_b] of valid samples,

    Δv = ∫ (τ_R + τ_L − f_R − f_L) dt / (r m_v),   Δω = L ∫ (τ_R − τ_L − f_R + f_L) dt / (r J),
    f_j = c tanh(φ̇_j/ω_ε) + b φ̇_j,

the integrals by Simpson's rule over the logged samples (its error falls as dt⁴: at 100 Hz the
trapezoid's left the friction 50 % off on a noise-free log). The measured velocity changes are the data
(noise in them does not bias the fit); each equation is weighted by its own residual scale (two passes). The
covariance is s² (JᵀJ)⁻¹ of the weighted residuals; the windows are one sample apart, so that no two share a
measured velocity (sharing it, the residuals of neighbouring windows are correlated and the yaw inertia's
interval came out √2 too narrow on noisy logs of known truth). A parameter the log does not excite, a
combination of parameters it cannot separate (a column of the scaled Jacobian nearly a combination of others)
and the inertia of an equation that explains too little of its velocity changes (a log that never turns the
robot says nothing of J) are fixed at the base preset's value, and said so.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import optimize, stats

from wmrlab.identification.estimates import CONFIDENCE, PARAMETERS
from wmrlab.identification.motion import Motion, runs

WINDOW_SECONDS = 0.1
MAX_CONDITION = 1e4  # of the column-scaled Jacobian: beyond it the parameters are not separable
MIN_EXPLAINED = 0.9  # of Σ Δv² (Σ Δω²) by the fitted equation: below it the log does not determine m_v (J)


@dataclass(frozen=True)
class Fit:
    """The fitted vector (fixed entries at the base's value), its covariance over the free entries (zero rows
    and columns for the fixed), which were free, the residual scales of the two equations and why any
    entry was fixed."""

    values: np.ndarray
    covariance: np.ndarray
    free: np.ndarray
    scales: tuple[float, float]
    windows: int
    notes: dict[str, str]

    def interval(self, i: int, dof: int) -> tuple[float, float]:
        half = stats.t.ppf(0.5 + CONFIDENCE / 2, max(dof, 1)) * np.sqrt(self.covariance[i, i])
        return float(self.values[i] - half), float(self.values[i] + half)


def window_integrals(values: np.ndarray, dt: float, bounds: np.ndarray) -> np.ndarray:
    """∫ over each window [a, b] (sample indices, b − a even) of the sampled `values`, by Simpson's rule."""
    width = int(bounds[0, 1] - bounds[0, 0])
    weights = np.ones(width + 1)
    weights[1:-1:2], weights[2:-1:2] = 4.0, 2.0
    return values[bounds[:, :1] + np.arange(width + 1)] @ weights * (dt / 3.0)


def windows(m: Motion, seconds: float = WINDOW_SECONDS) -> np.ndarray:
    """(a, b) sample indices of the windows, one sample apart, each inside one run of valid samples."""
    width = max(2, 2 * int(round(seconds / m.dt / 2)))  # even, for Simpson's rule
    out = [(a, a + width) for start, stop in runs(m.valid) for a in range(start, stop - width, width + 1)]
    return np.asarray(out, dtype=int).reshape(-1, 2)


def regressors(m: Motion, bounds: np.ndarray, eps: float, r: float, L: float,
               d: float = 0.0) -> dict[str, np.ndarray]:
    """Δv, Δω and the window integrals of the torque, Coulomb and viscous terms of both equations, and of
    the rigid body's d ω² and d ω v (`plant`; zero for d = 0)."""
    tr, tl = np.nan_to_num(m.tau_r), np.nan_to_num(m.tau_l)
    hr, hl = np.tanh(np.nan_to_num(m.speed_r) / eps), np.tanh(np.nan_to_num(m.speed_l) / eps)
    sr, sl = np.nan_to_num(m.speed_r), np.nan_to_num(m.speed_l)
    dt = m.dt
    def integral(values):
        return window_integrals(values, dt, bounds)

    return {"dv": m.v[bounds[:, 1]] - m.v[bounds[:, 0]], "dw": m.omega[bounds[:, 1]] - m.omega[bounds[:, 0]],
            "A": integral(tr + tl) / r, "Cs": integral(hr + hl) / r, "Vs": integral(sr + sl) / r,
            "B": L * integral(tr - tl) / r, "Cd": L * integral(hr - hl) / r, "Vd": L * integral(sr - sl) / r,
            "Qv": d * integral(np.nan_to_num(m.omega) ** 2),
            "Qw": d * integral(np.nan_to_num(m.omega) * np.nan_to_num(m.v))}


def _residuals(theta, g, scales):
    mass_v, yaw, c, b = theta
    mass_t = mass_v - g["wheel_mass"]
    rv = g["dv"] - (g["A"] - c * g["Cs"] - b * g["Vs"] + mass_t * g["Qv"]) / mass_v
    rw = g["dw"] - (g["B"] - c * g["Cd"] - b * g["Vd"] - mass_t * g["Qw"]) / yaw
    return np.concatenate([rv / scales[0], rw / scales[1]])


def _solve(g, start, free, scales):
    def residuals(x):
        theta = start.copy()
        theta[free] = x
        return _residuals(theta, g, scales)

    lower = np.array([1e-9, 1e-9, 0.0, 0.0])[free]
    x0 = np.clip(start[free], lower + 1e-12, None)
    solved = optimize.least_squares(residuals, x0, bounds=(lower, np.inf), x_scale="jac", method="trf")
    theta = start.copy()
    theta[free] = solved.x
    return theta, solved.jac, solved.fun


def _unseparable(jac: np.ndarray, names: list[str]) -> tuple[int, str] | None:
    """The entry to fix and the reason, when the column-scaled Jacobian is (nearly) rank-deficient."""
    norms = np.linalg.norm(jac, axis=0)
    if (norms == 0).any():
        i = int(np.flatnonzero(norms == 0)[-1])
        return i, "the log does not excite it (its term is zero throughout)"
    _, singular, vt = np.linalg.svd(jac / norms, full_matrices=False)
    if singular[-1] * MAX_CONDITION >= singular[0]:
        return None
    direction = vt[-1]
    involved = [names[i] for i in np.flatnonzero(np.abs(direction) > 0.3)]
    i = int(np.flatnonzero(np.abs(direction) > 0.3)[-1])
    others = ", ".join(n for n in involved if n != names[i]) or "the others"
    return i, f"not separable from {others} in this log"


def _unexplained(fun, n, scales, g, free) -> tuple[int | None, str]:
    """The inertia of an equation that explains less than MIN_EXPLAINED of its velocity changes (the log
    hardly accelerates the robot along v, or hardly turns it), and why; (None, "") when both explain
    enough."""
    for index, (part, scale, data, words) in enumerate(((fun[:n], scales[0], g["dv"], "speeds it up or down"),
                                                        (fun[n:], scales[1], g["dw"], "turns it"))):
        total = float(data @ data)
        explained = 1.0 - float(scale * scale * (part @ part)) / total if total > 0 else 0.0
        if free[index] and explained < MIN_EXPLAINED:
            return index, (f"the log hardly {words}: its equation explains {max(explained, 0.0):.0%} of the "
                           f"changes in {'v' if index == 0 else 'ω'} (needs {MIN_EXPLAINED:.0%})")
    return None, ""


def fit_equations(m: Motion, base: np.ndarray, eps: float, r: float, L: float,
                  seconds: float = WINDOW_SECONDS, coupling: tuple[float, float] = (0.0, 0.0)) -> Fit:
    """The least-squares fit from the base vector (m_v, J, c, b); see the module's docstring. `coupling`:
    the rigid body's (d, 2 J_w/r²) (`plant`), (0, 0) for the appendix model."""
    bounds = windows(m, seconds)
    if len(bounds) < 8:
        raise ValueError(f"{len(bounds)} windows of valid samples")
    g = {**regressors(m, bounds, eps, r, L, coupling[0]), "wheel_mass": coupling[1]}
    free, notes = np.ones(4, bool), {}
    scales = (float(np.std(g["dv"])) or 1.0, float(np.std(g["dw"])) or 1.0)
    start = base.astype(float).copy()
    n = len(bounds)
    for _ in range(5):
        theta, jac, fun = _solve(g, start, free, scales)
        names = [PARAMETERS[i] for i in np.flatnonzero(free)]
        problem = _unseparable(jac, names)
        if problem is not None:
            index, reason = int(np.flatnonzero(free)[problem[0]]), problem[1]
        else:
            index, reason = _unexplained(fun, n, scales, g, free)
            if index is None:
                break
        notes[PARAMETERS[index]] = reason
        free[index] = False
        start[index] = base[index]
    for _ in range(2):  # weight each equation by its own residual scale, then refit
        rv, rw = fun[:n] * scales[0], fun[n:] * scales[1]
        scales = (float(np.sqrt(np.mean(rv**2))) or scales[0], float(np.sqrt(np.mean(rw**2))) or scales[1])
        theta, jac, fun = _solve(g, theta, free, scales)
    dof = fun.size - int(free.sum())
    covariance = np.zeros((4, 4))
    index = np.flatnonzero(free)
    inverse = np.linalg.pinv(jac.T @ jac)
    covariance[np.ix_(index, index)] = float(fun @ fun) / max(dof, 1) * inverse
    return Fit(theta, covariance, free, scales, n, notes)

