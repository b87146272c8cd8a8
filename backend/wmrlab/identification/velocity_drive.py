"""A velocity-commanded robot's drive from its log: each of v and ω following its command as a first-order
lag, v̇ = (v_c − v)/T_v and ω̇ = (ω_c − ω)/T_ω, fitted by least squares on the lag integrated over windows
(Δv = ∫ (v_c − v) dt / T_v, Simpson's rule, windows one sample apart, as the torque fit), with 95 %
intervals; and the drive's limits as the log shows them (the largest |v|, |ω| and window-mean |v̇|, |ω̇|
reached). The held-out end of the log is predicted by the lag and by an instant drive (v = v_c)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import stats

from wmrlab.errors import SpecError
from wmrlab.identification.estimates import CONFIDENCE
from wmrlab.identification.motion import runs
from wmrlab.identification.regression import window_integrals
from wmrlab.logs import LogSeries

WINDOW_SECONDS = 0.1


@dataclass(frozen=True)
class Lag:
    """One channel's time constant [s] with its interval, and the largest speed and acceleration reached."""

    channel: str
    time_constant: float
    low: float
    high: float
    peak: float
    peak_rate: float

    def as_dict(self) -> dict:
        return dict(self.__dict__)


@dataclass(frozen=True)
class VelocityDrive:
    source: str
    lags: list[Lag]
    heldout: dict

    def lag(self, channel: str) -> Lag:
        return next(lag for lag in self.lags if lag.channel == channel)

    def as_dict(self) -> dict:
        return {"source": self.source, "lags": [lag.as_dict() for lag in self.lags], "heldout": self.heldout,
                "confidence": CONFIDENCE}


def _windows(valid: np.ndarray, width: int) -> np.ndarray:
    out = [(a, a + width) for start, stop in runs(valid) for a in range(start, stop - width, width + 1)]
    return np.asarray(out, dtype=int).reshape(-1, 2)


def lag_terms(t, command, measured, valid, name) -> tuple[np.ndarray, np.ndarray, float]:
    """The lag's regression over windows one sample apart: x = ∫ (u − x) dt, y = Δx (y = x/T), and the
    windows' length [s]."""
    dt = float(t[1] - t[0])
    width = max(2, 2 * int(round(WINDOW_SECONDS / dt / 2)))
    bounds = _windows(valid, width)
    if len(bounds) < 8:
        raise SpecError("log", name, f"{len(bounds)} windows with both {name} and its command; at least 8")
    x = window_integrals(np.nan_to_num(command - measured), dt, bounds)
    y = measured[bounds[:, 1]] - measured[bounds[:, 0]]
    return x, y, width * dt


def lag_rate(x: np.ndarray, y: np.ndarray, name: str) -> tuple[float, float]:
    """The least-squares rate 1/T of y = x/T and the half width of its interval."""
    if not x @ x > 0:
        raise SpecError("log", name,
                        f"its command never differs from {name}: the drive's lag is not in the log")
    rate = float(x @ y / (x @ x))  # 1/T
    residual = y - rate * x
    dof = max(len(y) - 1, 1)
    half = stats.t.ppf(0.5 + CONFIDENCE / 2, dof) * np.sqrt(float(residual @ residual) / dof / float(x @ x))
    if not rate - half > 0:
        raise SpecError("log", name, f"the lag's rate 1/T = {rate:.4g} ± {half:.2g} 1/s is not positive: "
                                     f"the log does not show {name} following its command")
    return rate, float(half)


def _fit(t, command, measured, valid, name) -> Lag:
    x, y, window = lag_terms(t, command, measured, valid, name)
    rate, half = lag_rate(x, y, name)
    finite = measured[valid]
    return Lag(name, 1.0 / rate, float(1.0 / (rate + half)), float(1.0 / (rate - half)),
               float(np.max(np.abs(finite))), float(np.max(np.abs(y))) / window)


def predict_lag(t, command, measured, valid, time_constant):
    """The lag (exact for a command linear between samples) from the measured value at each run's start."""
    out = np.full(t.size, np.nan)
    dt = float(t[1] - t[0])
    decay = np.exp(-dt / time_constant) if time_constant > 0 else 0.0
    for a, b in runs(valid):
        out[a] = measured[a]
        for k in range(a, b - 1):
            # x' = (u − x)/T with u linear over the step: exact solution
            u0, u1 = command[k], command[k + 1]
            slope = (u1 - u0) / dt
            out[k + 1] = u1 - slope * time_constant + (out[k] - u0 + slope * time_constant) * decay
    return out


def identify_velocity_drive(series: LogSeries, holdout: float = 0.3) -> VelocityDrive:
    """Fit the drive's lags on the first 1 − `holdout` of the log and predict the rest (see the module)."""
    if not series.has("v_c", "omega_c", "v", "omega"):
        raise SpecError("log", series.source,
                        "needs the commanded (/cmd_vel) and measured (/odom twist) v and ω")
    t = series.t
    cut = t[0] + (1.0 - holdout) * (t[-1] - t[0])
    lags, heldout = [], {}
    for command, measured in (("v_c", "v"), ("omega_c", "omega")):
        u, x = series.channels[command], series.channels[measured]
        valid = np.isfinite(u) & np.isfinite(x)
        lag = _fit(t, u, x, valid & (t < cut), measured)
        lags.append(lag)
        test = valid & (t >= cut)
        for label, constant in (("lag", lag.time_constant), ("instant", 0.0)):
            predicted = predict_lag(t, u, x, test, constant)
            error = (predicted - x)[test]
            rms = float(np.sqrt(np.mean(error**2))) if error.size else None
            heldout.setdefault(label, {})[f"rms_{measured}"] = rms
    return VelocityDrive(series.source, lags, heldout)
