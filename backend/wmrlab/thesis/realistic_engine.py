"""The realistic reproduction's MuJoCo column: Tables 5.10–5.15's runs again with MuJoCo as the plant, on the
thesis robot with its DC motors and on the TurtleBot3 Burger as built, each with the thesis's gains and with
the gains tuned for the thesis machine, the controller at the reproduction's rate.

The thesis robot's runs are `realistic.on_the_machine`'s scenarios with `[plant] engine = "mujoco"` (the
generated model). The Burger's keep each scenario's trajectory, start, horizon and step, on the Burger as built
(`as_built = true`: its motors and encoders) at the same rate: the thesis's gains and trajectories were made for a
120-kg robot, and the column shows what they do to a 1-kg one.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from pathlib import Path

from wmrlab.core import simulate
from wmrlab.core.limits import LOST_TRACKING_EPOSE
from wmrlab.scenario import ScenarioSpec
from wmrlab.thesis.realistic import comparison_entries, comparison_runs, on_the_machine

# the robots of the column, in its order, and their labels
ENGINE_ROBOTS = {"thesis": "thesis robot", "turtlebot3_burger": "TurtleBot3 Burger"}


@dataclass(frozen=True)
class EngineCell:
    """One run of a comparison table in MuJoCo: which table, controller, gains and robot, and how it went."""

    table: str
    controller: str
    gains: str  # "thesis" or "tuned"
    robot: str  # a key of ENGINE_ROBOTS
    rms_epose: float  # m; of the samples before the divergence when diverged
    diverged_at: float | None
    final_epose: float  # m, the largest e_pose over the last 10 % of the run

    @property
    def tracks(self) -> bool:
        return self.diverged_at is None and self.final_epose <= LOST_TRACKING_EPOSE

    @property
    def status(self) -> str:
        if self.diverged_at is not None:
            return f"diverged at {self.diverged_at:g} s"
        return f"{self.rms_epose:.4f}" + ("" if self.tracks else " (lost tracking)")

    def as_dict(self) -> dict:
        return {**asdict(self), "tracks": self.tracks, "status": self.status}


def in_mujoco(spec: ScenarioSpec, rate: float, gains: dict[str, float] | None, robot: str) -> ScenarioSpec:
    """`spec` with MuJoCo as the plant, on the thesis robot with its motors or on the Burger as built, the
    controller at `rate`."""
    if robot == "thesis":
        data = on_the_machine(spec, rate, gains).model_dump(mode="json", exclude={"robot_preset"})
        data["plant"] = {**(data.get("plant") or {}), "engine": "mujoco"}
        return ScenarioSpec.parse(data)
    data = spec.model_dump(mode="json", exclude={"robot_preset"})
    data.update(robot=robot, as_built=True, control={"rate": rate}, plant={"engine": "mujoco"},
                actuator=None, sensors=None)
    if gains is not None:
        data["gains"] = gains
    return ScenarioSpec.parse(data)


def mujoco_columns(rate: float, tuned_gains: dict[str, dict[str, float]],
                   directory: Path | None = None) -> list[EngineCell]:
    """Every comparison run in MuJoCo on each robot of ENGINE_ROBOTS, with the thesis's gains and (for the
    controllers in `tuned_gains`) the tuned ones."""
    entries, specs = comparison_entries(directory)
    cells = []
    for entry, spec, source, gains in comparison_runs(entries, specs, tuned_gains):
        for robot in ENGINE_ROBOTS:
            metrics = simulate(in_mujoco(spec, rate, gains, robot).to_setup()).metrics
            cells.append(EngineCell(table=entry["table"], controller=spec.controller, gains=source, robot=robot,
                                    rms_epose=metrics.rms_epose, diverged_at=metrics.diverged_at,
                                    final_epose=metrics.final_epose))
    return cells
