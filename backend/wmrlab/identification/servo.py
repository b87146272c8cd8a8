"""A velocity-commanded robot's drive as wmrlab's velocity servo (`[actuator] type = "velocity_servo"`):
each wheel's speed φ̇ follows its setpoint φ̇* = (v_c ± L ω_c)/r, clipped to ±speed_limit, as one
first-order lag of T_v (`wmrlab.core.motor`).

T_v is fitted on both wheels together (the lag's windows as in `velocity_drive`). The speed limit is the
largest wheel speed the log reaches only where the log shows the drive saturating there: the unclipped lag would have
gone more than `SATURATION_MARGIN` beyond it. Then T_v is fitted again with the setpoints clipped there.
Otherwise, and always for the torque limit (the log has no torques), the base servo's values are kept.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from wmrlab.core.motor import Actuator
from wmrlab.core.robot import RobotParams
from wmrlab.errors import SpecError
from wmrlab.identification.velocity_drive import lag_rate, lag_terms, predict_lag
from wmrlab.logs import LogSeries

SATURATION_MARGIN = 0.02


@dataclass(frozen=True)
class ServoEstimate:
    """The identified servo: T_v [s] with its 95 % interval, the limits, and what was kept from the base."""

    time_constant: float
    low: float
    high: float
    speed_limit: float
    speed_limit_from_log: bool
    servo_torque_limit: float
    peak_speed: float  # the largest |φ̇| the log reaches [rad/s]
    peak_unclipped: float  # the largest |φ̇| the unclipped lag predicts on the log's setpoints [rad/s]
    notes: list[str] = field(default_factory=list)

    def actuator(self) -> Actuator:
        return Actuator("velocity_servo", speed_time_constant=self.time_constant,
                        speed_limit=self.speed_limit, servo_torque_limit=self.servo_torque_limit)

    def as_dict(self) -> dict:
        return dict(self.__dict__)


def require_commands(series: LogSeries) -> None:
    """A SpecError unless the log has the commanded v, ω and measured wheel speeds or v, ω."""
    measured = series.has("v", "omega") or series.has("phi_dot_r", "phi_dot_l")
    if not series.has("v_c", "omega_c") or not measured:
        raise SpecError("log", series.source, "needs the commanded (/cmd_vel) v and ω and the measured wheel "
                                              "speeds (/joint_states) or v and ω (/odom twist)")


def wheels(series: LogSeries, robot: RobotParams, cut: float = np.inf):
    """[(setpoint, speed, valid)] for the right and left wheel, valid on the part of the log before `cut`."""
    r, L = robot.wheel_radius, robot.half_track
    ch = series.channels
    if series.has("phi_dot_r", "phi_dot_l"):
        speeds = ch["phi_dot_r"], ch["phi_dot_l"]
    else:
        speeds = (ch["v"] + L * ch["omega"]) / r, (ch["v"] - L * ch["omega"]) / r
    setpoints = (ch["v_c"] + L * ch["omega_c"]) / r, (ch["v_c"] - L * ch["omega_c"]) / r
    before = series.t < cut
    return [(u, x, np.isfinite(u) & np.isfinite(x) & before) for u, x in zip(setpoints, speeds)]


def _clipped(setpoint: np.ndarray, limit: float | None) -> np.ndarray:
    return setpoint if limit is None else np.clip(setpoint, -limit, limit)


def servo_speeds(t, setpoint, speed, valid, time_constant: float, limit: float | None = None) -> np.ndarray:
    """The servo's wheel speed: the lag of `time_constant` T_v behind its setpoint clipped at ±`limit` (None:
    unclipped), from the measured `speed` at the start of each run of `valid` samples."""
    return predict_lag(t, _clipped(setpoint, limit), speed, valid, time_constant)


def _fit(t, wheels, limit: float | None) -> tuple[float, float]:
    """The rate 1/T_v of both wheels together, with the setpoints clipped at `limit` if any."""
    xs, ys = [], []
    for u, x, valid in wheels:
        x_terms, y_terms, _ = lag_terms(t, _clipped(u, limit), x, valid, "the wheel speeds")
        xs.append(x_terms)
        ys.append(y_terms)
    return lag_rate(np.concatenate(xs), np.concatenate(ys), "the wheel speeds")


def identify_servo(series: LogSeries, robot: RobotParams, base_servo: Actuator,
                   holdout: float = 0.3) -> ServoEstimate:
    """The velocity servo of a log with commands and velocities (see the module), fitted on its first
    1 − `holdout`; `robot` gives r and L, `base_servo` the values the log cannot give."""
    require_commands(series)
    t = series.t
    both = wheels(series, robot, t[0] + (1.0 - holdout) * (t[-1] - t[0]))
    rate, half = _fit(t, both, None)
    peak = max(float(np.max(np.abs(x[valid]))) for _, x, valid in both)
    unclipped = max(float(np.nanmax(np.abs(servo_speeds(t, u, x, valid, 1.0 / rate)[valid])))
                    for u, x, valid in both)
    saturated = peak > 0 and unclipped > (1.0 + SATURATION_MARGIN) * peak
    if saturated:
        rate, half = _fit(t, both, peak)
    notes = [f"servo_torque_limit: the base's {base_servo.servo_torque_limit:g} N·m (the log has no torques)"]
    if saturated:
        notes.append(f"speed_limit: the largest wheel speed reached, {peak:.4g} rad/s; the unclipped lag "
                     f"would have reached {unclipped:.4g} rad/s")
    else:
        notes.append(f"speed_limit: the base's {base_servo.speed_limit:g} rad/s (the log does not saturate: "
                     f"its largest wheel speed {peak:.4g} rad/s is what its setpoints ask for)")
    return ServoEstimate(1.0 / rate, 1.0 / (rate + half), 1.0 / (rate - half),
                             peak if saturated else base_servo.speed_limit, saturated,
                             base_servo.servo_torque_limit, peak, unclipped, notes)
