"""The verdicts `wmrlab simulate` prints under a run's metrics: why a run failed, in words.

The rules are wmrlab.core.limits' (the API's run verdict): lost tracking, a peak torque beyond the actuators'
limit (divergence is the line `simulate` prints on stderr); then the share of the run at each limit of the
realism layers, and the reference's top speed against the robot's where the robot's is known (a preset's
published top speed, else its DC motor's no-load speed).
"""

from __future__ import annotations

import numpy as np

from wmrlab.core.limits import LOST_TRACKING_EPOSE, actuator_torque_limit, exceeds_torque_limit, lost_tracking

_LIMITS = (("torque_limit_time", "the torque limit"), ("current_limit_time", "the current limit I_max"),
           ("voltage_limit_time", "the voltage limit V_max"))


def verdict_lines(spec, result) -> list[str]:
    """One sentence per verdict of a run of `spec` (a ScenarioSpec); empty when nothing is wrong."""
    metrics = result.metrics
    lines = []
    if lost_tracking(metrics.final_epose, metrics.diverged):
        lines.append(f"lost tracking: e_pose reaches {metrics.final_epose:.3g} m in the last 10 % of the run "
                     f"(above {LOST_TRACKING_EPOSE:g} m)")
    limit = actuator_torque_limit(spec.normalised())
    if exceeds_torque_limit(metrics.peak_torque, limit):
        ratio = metrics.peak_torque / limit.value
        lines.append(f"peak torque {metrics.peak_torque:.4g} N·m is {ratio:.3g} × "
                     f"the actuators' limit of {limit.value:g} N·m ({limit.source})")
    for name, words in _LIMITS:
        share = getattr(metrics, name, 0.0)
        if share > 0:
            lines.append(f"at {words} {100 * share:.3g} % of the time")
    speed = _reference_top_speed(result)
    top = _robot_top_speed(spec)
    if top is not None and speed > top[0]:
        lines.append(f"the reference moves at up to {speed:.3g} m/s, above the robot's top speed of "
                     f"{top[0]:.3g} m/s ({top[1]})")
    return lines


def _reference_top_speed(result) -> float:
    """max |ṗ_r| [m/s] over the run, by differences of the reference's positions."""
    t, x, y = result["t"], result["x_r"], result["y_r"]
    if len(t) < 2:
        return 0.0
    return float(np.max(np.hypot(np.diff(x), np.diff(y)) / np.diff(t)))


def _robot_top_speed(spec) -> tuple[float, str] | None:
    """The simulated robot's top speed [m/s] and where it comes from, or None when it is not known."""
    from wmrlab.scenario import robots

    if spec.robot_preset is not None and robots.get(spec.robot_preset).max_speed is not None:
        return robots.get(spec.robot_preset).max_speed, f"{spec.robot_preset}'s published top speed"
    actuator = spec.actuator.build()
    if actuator.is_motor:
        no_load = actuator.voltage_limit / (actuator.back_emf_constant * actuator.gear_ratio)  # wheel rad/s
        body = spec.plant.over(spec.robot) if spec.plant is not None else spec.robot
        return no_load * body.wheel_radius, "the DC motor's no-load speed at V_max"
    return None
