"""The quantities a campaign may vary, their units and ranges, and how a sampled value enters a simulation.

Names are dotted paths into a scenario: `disturbance.amplitude` [N·m] and `disturbance.frequency` [rad/s]
of τ_d = A sin(f t) (section 5.2.3); `initial_pose.x`, `.y` [m] and `.theta` [rad]; `plant.mass`,
`plant.inertia`, `plant.com_offset`, `plant.wheel_radius`, `plant.half_track` of the simulated robot
(Table 3.1) while the controller keeps its nominal model (interpretation 9), and `plant.torque_limit`, the
actuator limit τ_max; `control.rate` [Hz], the sampled controller's rate (realism interpretation 1; 1/rate a whole
multiple of dt); `plant.engine`, the physics engine of the plant, an index into `ENGINES` (0 wmrlab's own
model, 1 MuJoCo; its axis lists the engines by name). Ranges are those a scenario file accepts (`wmrlab.scenario`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, replace

from wmrlab.core.control_rate import SampledControl
from wmrlab.core.engines.spec import ENGINES, PlantEngine
from wmrlab.core.setup import Disturbance, SimulationSetup
from wmrlab.scenario.engine import ENGINE_FIELDS


@dataclass(frozen=True)
class Quantity:
    name: str
    unit: str
    low: float
    high: float
    low_open: bool = False  # the value must exceed `low` (a mass, a radius)
    relative: bool = False  # may be given as a percentage of the base scenario's value (plant parameters)

    def admits(self, value: float) -> bool:
        if not math.isfinite(value) or value > self.high:
            return False
        return value > self.low if self.low_open else value >= self.low

    def allowed(self) -> str:
        return f"{self.low:g} {'<' if self.low_open else '<='} {self.name} <= {self.high:g}" + \
            (f" {self.unit}" if self.unit else "")


QUANTITIES: dict[str, Quantity] = {q.name: q for q in (
    Quantity("disturbance.amplitude", "N·m", -1e4, 1e4),
    Quantity("disturbance.frequency", "rad/s", 0.0, 1e4),
    Quantity("initial_pose.x", "m", -1e4, 1e4),
    Quantity("initial_pose.y", "m", -1e4, 1e4),
    Quantity("initial_pose.theta", "rad", -1e4, 1e4),
    Quantity("plant.mass", "kg", 0.0, 1e4, low_open=True, relative=True),
    Quantity("plant.inertia", "kg·m²", 0.0, 1e4, low_open=True, relative=True),
    Quantity("plant.com_offset", "m", -10.0, 10.0, relative=True),
    Quantity("plant.wheel_radius", "m", 0.0, 10.0, low_open=True, relative=True),
    Quantity("plant.half_track", "m", 0.0, 10.0, low_open=True, relative=True),
    Quantity("plant.torque_limit", "N·m", 0.0, 1e5, low_open=True),
    Quantity("control.rate", "Hz", 0.0, 1e5, low_open=True),
    Quantity("plant.engine", "", 0.0, len(ENGINES) - 1.0),  # last: the campaigns before it draw as they did
)}

# The order in which quantities are expanded and drawn, whatever the order of the document.
ORDER: tuple[str, ...] = tuple(QUANTITIES)

_POSE_INDEX = {"x": 0, "y": 1, "theta": 2}


def base_value(name: str, scenario: Mapping) -> float | None:
    """The quantity's value in a normalised scenario (`ScenarioSpec.normalised()`); None for no torque limit."""
    group, key = name.split(".")
    if group == "initial_pose":
        return float(scenario["initial_pose"][_POSE_INDEX[key]])
    if group == "disturbance":
        return float(scenario["disturbance"][key])
    if group == "control":  # absent from a normalised scenario with continuous control
        rate = (scenario.get("control") or {}).get("rate")
        return None if rate is None else float(rate)
    plant = scenario.get("plant") or scenario["robot"]
    if key == "engine":
        return float(ENGINES.index(plant.get("engine") or "wmrlab"))
    value = plant[key]
    return None if value is None else float(value)


def apply_to_setup(setup: SimulationSetup, values: Mapping[str, float]) -> SimulationSetup:
    """`setup` with the sampled values put in (the nominal model `robot` stays as it is)."""
    pose = list(setup.initial_pose)
    disturbance = {"amplitude": setup.disturbance.amplitude, "frequency": setup.disturbance.frequency}
    plant: dict[str, float] = {}
    changes: dict = {}
    for name, value in values.items():
        group, key = name.split(".")
        if group == "initial_pose":
            pose[_POSE_INDEX[key]] = float(value)
        elif group == "disturbance":
            disturbance[key] = float(value)
        elif group == "control":
            changes["control"] = SampledControl(float(value), setup.control.delay)
        elif key == "engine":  # the base's MuJoCo fields, if it has them, else a generated model
            changes["engine"] = None if ENGINES[int(value)] == "wmrlab" else (setup.engine or PlantEngine())
        else:
            plant[key] = float(value)
    changes.update({"initial_pose": tuple(pose), "disturbance": Disturbance(**disturbance)})
    if plant:
        changes["plant"] = replace(setup.plant_params, **plant)
    return replace(setup, **changes)


def apply_to_scenario(scenario: Mapping, values: Mapping[str, float]) -> dict:
    """A normalised scenario dict with the sampled values put in: the same simulation as `apply_to_setup`."""
    out = {**scenario, "initial_pose": list(scenario["initial_pose"]), "disturbance": dict(scenario["disturbance"])}
    plant: dict[str, float] = {}
    for name, value in values.items():
        group, key = name.split(".")
        if group == "initial_pose":
            out["initial_pose"][_POSE_INDEX[key]] = float(value)
        elif group == "disturbance":
            out["disturbance"][key] = float(value)
        elif group == "control":
            out["control"] = {**(scenario.get("control") or {"rate": None, "delay": 0}), "rate": float(value)}
        elif key == "engine":
            plant[key] = ENGINES[int(value)]
        else:
            plant[key] = float(value)
    if plant:
        base = dict(scenario.get("plant") or scenario["robot"])
        if plant.get("engine") == "wmrlab":  # wmrlab's own model: none of the MuJoCo plant's fields
            base = {k: v for k, v in base.items() if k not in ENGINE_FIELDS}
            del plant["engine"]
        out["plant"] = {**base, **plant}
    return out
