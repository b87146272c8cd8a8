"""The identified robot as a file: a `[robot]` table that a scenario names as `robot = "myrobot.toml"` (or
pastes), with the log it came from and the fit's figures as comments."""

from __future__ import annotations

import math

from wmrlab.identification.estimates import CONFIDENCE, MEANING
from wmrlab.identification.identification import Identification


def _number(value: float) -> str:
    return repr(float(value)) if math.isfinite(value) else "nan"


def _figures(figures: dict) -> str:
    pose = "-" if figures["rms_pose"] is None else f"{figures['rms_pose']:.4g} m"
    return f"RMS v {figures['rms_v']:.4g} m/s, ω {figures['rms_omega']:.4g} rad/s, pose {pose}"


def preset_text(result: Identification) -> str:
    """The TOML text of the identified robot (see the module's docstring)."""
    log = result.log
    lines = [f"# Identified by `wmrlab identify` from the log {result.source!r}: {log['duration']:.2f} s at "
             f"{log['rate']:.4g} Hz, {log['samples']} samples, {log['gaps']} gaps, {log['outliers']} "
             f"outliers; wheel speeds from its {log['speeds_from']}",
             f"# base robot: {result.base_name or 'a [robot] table'}; {CONFIDENCE:.0%} confidence intervals"]
    for e in result.estimates:
        if e.identified:
            lines.append(f"# {e.name} ({MEANING[e.name]}) = {e.value:.6g} {e.unit}, "
                         f"[{e.low:.6g}, {e.high:.6g}]")
        else:
            lines.append(f"# {e.name} ({MEANING[e.name]}) = {e.value:.6g} {e.unit}: {e.note}")
    lines += [f"# not from this log: {note}" for note in result.notes]
    fit, held = result.fit, result.heldout
    lines.append(f"# fit on the first {fit['samples']} samples, simulated: {_figures(fit['simulated'])}")
    lines.append(f"# held-out prediction from {held['from']:.2f} s: this robot "
                 f"{_figures(held['identified'])}; the base {_figures(held['base'])}")
    p = result.robot
    lines += ["", "[robot]", f"mass = {_number(p.mass)}", f"inertia = {_number(p.inertia)}",
              f"wheel_radius = {_number(p.wheel_radius)}", f"half_track = {_number(p.half_track)}",
              f"com_offset = {_number(p.com_offset)}"]
    if p.torque_limit is not None:
        lines.append(f"torque_limit = {_number(p.torque_limit)}")
    lines += [f"wheel_inertia = {_number(p.wheel_inertia)}",
              f"wheel_friction = [{_number(p.wheel_friction[0])}, {_number(p.wheel_friction[1])}]",
              f"friction_smoothing = {_number(p.friction_smoothing)}"]
    return "\n".join(lines) + "\n"
