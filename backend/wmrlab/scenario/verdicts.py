"""Why a run failed, in words: the verdicts `wmrlab simulate` prints and GET /api/runs/{id}/verdicts serves.

Read from a normalised scenario (`ScenarioSpec.normalised()`, as stored with a run), the run's metrics and,
when the series is at hand, the reference's top speed:

- diverged (at t), lost tracking (wmrlab.core.limits' rule), a peak torque beyond the actuators' limit;
- the share of the run at each limit of the realism layers (torque, current I_max, voltage V_max);
- the reference's top speed against the robot's, where the robot's is known (a preset's published top speed,
  else its DC motor's no-load speed at V_max);
- the sample rate against the controller's bandwidth, where known: its fastest gain in 1/s (a loop of rate k
  held over a sample T overshoots for k·T > 1 and is unstable for k·T > 2, x_{k+1} = (1 − kT) x_k), and the
  derivative filter N of a PID-type controller against the Nyquist frequency rate/2.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from wmrlab.core import controllers
from wmrlab.core.limits import LOST_TRACKING_EPOSE, actuator_torque_limit, exceeds_torque_limit, lost_tracking
from wmrlab.core.motor import Actuator

LIMITS = (("torque_limit_time", "the torque limit"), ("current_limit_time", "the current limit I_max"),
          ("voltage_limit_time", "the voltage limit V_max"))


@dataclass(frozen=True)
class Verdict:
    """One reason in words; `kind` names the rule (diverged, lost_tracking, torque, a `*_limit_time` metric,
    top_speed, sample_rate, derivative_filter)."""

    kind: str
    text: str


def run_verdicts(scenario: Mapping[str, Any], metrics: Mapping[str, Any], diverged: bool = False,
                 diverged_at: float | None = None, reference_speed: float | None = None) -> list[Verdict]:
    """Every verdict of a run, most serious first; empty when nothing is wrong.

    Parameters
    ----------
    scenario
        The run's normalised scenario.
    metrics
        Its metrics by name (missing ones are skipped).
    diverged, diverged_at
        Whether and when [s] it diverged.
    reference_speed
        max |ṗ_r| [m/s] over the run (`reference_top_speed`); None skips the top-speed rule.
    """
    out = []
    if diverged:
        at = "" if diverged_at is None else f" at t = {diverged_at:g} s"
        out.append(Verdict("diverged", f"diverged{at}: the state became non-finite or the position error "
                                        "passed the divergence bound, and the simulation stopped"))
    final = metrics.get("final_epose")
    if lost_tracking(final, diverged):
        out.append(Verdict("lost_tracking", f"lost tracking: e_pose reaches {final:.3g} m in the last 10 % "
                                            f"of the run (above {LOST_TRACKING_EPOSE:g} m)"))
    limit = actuator_torque_limit(scenario)
    peak = metrics.get("peak_torque")
    if exceeds_torque_limit(peak, limit):
        out.append(Verdict("torque", f"peak torque {peak:.4g} N·m is {peak / limit.value:.3g} × the "
                                     f"actuators' limit of {limit.value:g} N·m ({limit.source})"))
    for name, words in LIMITS:
        share = metrics.get(name) or 0.0
        if share > 0:
            out.append(Verdict(name, f"at {words} {100 * share:.3g} % of the time"))
    top = robot_top_speed(scenario)
    if reference_speed is not None and top is not None and reference_speed > top[0]:
        out.append(Verdict("top_speed", f"the reference moves at up to {reference_speed:.3g} m/s, above the "
                                        f"robot's top speed of {top[0]:.3g} m/s ({top[1]})"))
    out += _rate_verdicts(scenario)
    return out


def reference_top_speed(t, x_r, y_r) -> float:
    """max |ṗ_r| [m/s] over a run, by differences of the reference's positions (0 below 2 samples)."""
    t, x_r, y_r = np.asarray(t, float), np.asarray(x_r, float), np.asarray(y_r, float)
    if len(t) < 2:
        return 0.0
    return float(np.max(np.hypot(np.diff(x_r), np.diff(y_r)) / np.diff(t)))


def robot_top_speed(scenario: Mapping[str, Any]) -> tuple[float, str] | None:
    """The simulated robot's top speed [m/s] and where it comes from, or None when it is not known."""
    from wmrlab.scenario import robots

    preset = scenario.get("robot_preset")
    if preset in robots.names() and robots.get(preset).max_speed is not None:
        return robots.get(preset).max_speed, f"{preset}'s published top speed"
    actuator = dict(scenario.get("actuator") or {})
    if actuator.get("type") != "dc_motor":
        return None
    motor = Actuator(**actuator)
    body = scenario.get("plant") or scenario.get("robot") or {}
    radius = body.get("wheel_radius")
    if radius is None:
        return None
    no_load = motor.voltage_limit / (motor.back_emf_constant * motor.gear_ratio)  # wheel rad/s
    return no_load * radius, "the DC motor's no-load speed at V_max"


def _rate_verdicts(scenario: Mapping[str, Any]) -> list[Verdict]:
    """The sample rate against the controller's known rates (see the module docstring)."""
    rate = (scenario.get("control") or {}).get("rate")
    name = scenario.get("controller")
    if rate is None or name not in controllers.names():
        return []
    controller = controllers.get(name)
    period = 1.0 / rate
    gains = scenario.get("gains") or {}
    rates = [(gains.get(g.name, g.default), g.title) for g in controller.gains if g.unit == "1/s"]
    out = []
    if rates:
        k, title = max(rates)
        if k * period > 1:
            out.append(Verdict("sample_rate", f"the {rate:g} Hz sample rate is slow for {title} = {k:.4g} "
                                              f"1/s: {title}·T = {k * period:.4g}, where a loop ẋ = −k·x held "
                                              "over each sample overshoots for k·T > 1 and is unstable for "
                                              "k·T > 2"))
    cutoff = scenario.get("derivative_filter")
    if "derivative_filter" in controller.options and cutoff is not None and cutoff / (2 * math.pi) > rate / 2:
        out.append(Verdict("derivative_filter", f"the derivative filter's bandwidth N = {cutoff:g} rad/s "
                                                f"({cutoff / (2 * math.pi):.3g} Hz) lies above the "
                                                f"{rate / 2:g} Hz Nyquist frequency of the sample rate"))
    return out
