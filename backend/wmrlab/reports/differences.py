"""What differs between compared runs: only the scenario fields, robot and plant parameters, layers and gains
whose values are not the same in every run, and a short label per run made of those differences
("BSC+NPID · τ_max 20.45 N·m", "BSC · tuned, tuning 3") for legends and headers.

Gains are named by where they come from — the thesis's (Tables 5.1, 5.2, 5.9), a tuning's, or custom — and a
gain row appears only between runs of one controller (other controllers have other gains).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from wmrlab.core.gains import CONTROLLER_LABELS, gains_dict, thesis_gains
from wmrlab.reports.compared_run import ComparedRun
from wmrlab.reports.describe import format_pose, trajectory_name

IGNORED = ("name", "gains", "controller")  # labels, not conditions; gains are compared on their own
UNITS = {"duration": "s", "dt": "s", "mass": "kg", "inertia": "kg·m²", "wheel_radius": "m", "half_track": "m",
         "com_offset": "m", "torque_limit": "N·m", "amplitude": "N·m", "frequency": "rad/s",
         "derivative_filter": "rad/s", "rate": "Hz", "delay": "samples", "encoder_ticks": "ticks/rev",
         "resistance": "Ω", "inductance": "H", "voltage_limit": "V", "current_limit": "A", "timestep": "s"}
SHORT = {"robot.torque_limit": "τ_max", "plant.torque_limit": "plant τ_max", "disturbance.amplitude": "τ_d",
         "disturbance.frequency": "τ_d frequency", "initial_pose": "from", "trajectory.type": "", "duration": "",
         "npid_delta": "Δ", "derivative_filter": "N"}
MAX_LABEL_PARTS = 3


@dataclass(frozen=True)
class Difference:
    field: str  # e.g. "robot.torque_limit", "gains.kx", "gains"
    values: dict[int, str]  # run id → the value as text


def gain_source(run: ComparedRun) -> str:
    if run.tuning_id is not None:
        return f"tuned, tuning {run.tuning_id}"
    try:
        thesis = gains_dict(thesis_gains(run.controller))
    except KeyError:
        return "custom gains"
    same = all(math.isclose(float(run.gains.get(k, math.nan)), v, rel_tol=1e-12) for k, v in thesis.items())
    return "thesis gains" if same else "custom gains"


def _flatten(value: Any, prefix: str, out: dict[str, Any]) -> None:
    if isinstance(value, Mapping):
        for key, item in value.items():
            _flatten(item, f"{prefix}.{key}" if prefix else str(key), out)
    else:
        out[prefix] = value


def conditions(run: ComparedRun) -> dict[str, Any]:
    """The run's scenario flattened ("plant.mass": 132.0); a plant equal to the robot is the robot's."""
    scenario = dict(run.scenario or {})
    if scenario.get("plant") is None and scenario.get("robot") is not None:
        scenario["plant"] = scenario["robot"]
    flat: dict[str, Any] = {}
    _flatten({k: v for k, v in scenario.items() if k not in IGNORED}, "", flat)
    return flat


def format_value(field: str, value: Any) -> str:
    if value is None:
        return "—"
    if field == "initial_pose" or field == "initial_velocity":
        return format_pose(value) if field == "initial_pose" and len(value) == 3 else f"[{', '.join(f'{v:g}' for v in value)}]"
    if field == "trajectory.type":
        return trajectory_name(str(value))
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return str(value)
    unit = UNITS.get(field.rsplit(".", 1)[-1], "")
    return f"{value:g} {unit}".strip()


def differences(runs: Sequence[ComparedRun]) -> list[Difference]:
    """The fields whose values differ between the runs, in the scenario's order, then the gains."""
    flats = [conditions(r) for r in runs]
    fields: list[str] = []
    for flat in flats:
        fields += [f for f in flat if f not in fields]
    out = []
    if len({r.controller for r in runs}) > 1:
        out.append(Difference("controller", {r.id: CONTROLLER_LABELS.get(r.controller, r.controller) for r in runs}))
    for field in fields:
        texts = {r.id: format_value(field, flat.get(field)) for r, flat in zip(runs, flats)}
        if len(set(texts.values())) > 1 and not _follows_the_robot(field, flats):
            out.append(Difference(field, texts))
    sources = {r.id: gain_source(r) for r in runs}
    same_controller = len({r.controller for r in runs}) == 1
    if len(set(sources.values())) > 1:
        out.append(Difference("gains", sources))
    if same_controller:
        names = [k for r in runs for k in r.gains]
        for name in dict.fromkeys(names):
            texts = {r.id: "—" if name not in r.gains else f"{r.gains[name]:.6g}" for r in runs}
            if len(set(texts.values())) > 1:
                out.append(Difference(f"gains.{name}", texts))
    return out


def _follows_the_robot(field: str, flats: Sequence[Mapping[str, Any]]) -> bool:
    """A plant field that is the robot's in every run (no plant of its own) repeats the robot's row."""
    if not field.startswith("plant."):
        return False
    twin = "robot." + field.removeprefix("plant.")
    return all(flat.get(field) == flat.get(twin) for flat in flats)


def _usual(values: Mapping[int, str]) -> str | None:
    """The value most runs share, when one value is the most common; None on a tie."""
    counts: dict[str, int] = {}
    for value in values.values():
        counts[value] = counts.get(value, 0) + 1
    ranked = sorted(counts.values(), reverse=True)
    if len(ranked) > 1 and ranked[0] == ranked[1]:
        return None
    return max(counts, key=counts.get)


def run_labels(runs: Sequence[ComparedRun], found: Sequence[Difference] | None = None) -> dict[int, str]:
    """Per run: its controller, then up to MAX_LABEL_PARTS of what sets it apart (a value most runs share, or
    one that is unset, says nothing; gains by source); the run id when nothing tells two runs apart."""
    found = differences(runs) if found is None else found
    # runs on different references: the type says it ("BSC+NPID · eight"), its parameters follow from it
    types_differ = any(d.field == "trajectory.type" for d in found)
    labels = {}
    for run in runs:
        parts = [CONTROLLER_LABELS.get(run.controller, run.controller)]
        for diff in found:
            if diff.field == "controller" or diff.field.startswith("gains."):
                continue
            if types_differ and diff.field.startswith("trajectory.") and diff.field != "trajectory.type":
                continue
            short = SHORT.get(diff.field, diff.field.replace(".", " ").replace("_", " "))
            value = diff.values[run.id]
            if value == "—" or value == _usual(diff.values):
                continue
            parts.append(f"{short} {value}".strip() if diff.field != "gains" else value)
            if len(parts) > MAX_LABEL_PARTS:
                break
        labels[run.id] = " · ".join(parts)
    counts: dict[str, int] = {}
    for label in labels.values():
        counts[label] = counts.get(label, 0) + 1
    return {i: (f"{label} #{i}" if counts[label] > 1 else label) for i, label in labels.items()}
