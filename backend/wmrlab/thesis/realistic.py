"""The thesis's comparison on the robot as it is built (`wmrlab reproduce --realistic`).

Tables 5.10–5.15's runs again on the thesis's robot with Table 3.1's DC motors (current limit 4 A, so at
most 20.45 N·m per wheel) and the controller at a stated rate: first with the thesis's GA gains, then with
gains tuned under the same layers at the thesis's GA budget (900 simulations, `experiments/tuning/machine/`).
Which controllers survive, which ranking of RMS e_pose holds, and what each costs in current and energy.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from pathlib import Path

from wmrlab.core import simulate
from wmrlab.core.gains import CONTROLLER_LABELS
from wmrlab.core.limits import LOST_TRACKING_EPOSE
from wmrlab.core.physical_bound import physical_bound
from wmrlab.paths import experiments_dir
from wmrlab.scenario import ScenarioSpec, load_document, load_scenario
from wmrlab.tuning.runner import run_tuning
from wmrlab.tuning.spec import TuningSpec

# Placed in the thesis package: above the core, the tuning package and the reports, below the CLI and API.

COMPARISON_TABLES = ("5.10", "5.11", "5.12", "5.13", "5.14", "5.15")
DEFAULT_RATE = 100.0  # Hz
# The rates the dashboard offers: from a TurtleBot-like 25 Hz to 1 kHz, each dividing the thesis's dt = 1 ms.
STATED_RATES = (25.0, 50.0, 100.0, 200.0, 500.0, 1000.0)


@dataclass(frozen=True)
class RealisticRow:
    table: str
    controller: str
    label: str
    trajectory: str
    initial_pose: list[float]
    gains: str  # "thesis" or "tuned"
    rms_epose: float
    diverged: bool
    diverged_at: float | None
    peak_current: float  # A
    electrical_energy: float  # J
    torque_limit_time: float  # fraction of the run at τ_max (the torque command is clipped before the drive)
    current_limit_time: float
    rms_ex: float = 0.0  # m
    rms_ey: float = 0.0  # m
    rms_eth: float = 0.0  # rad
    peak_voltage: float = 0.0  # V
    voltage_limit_time: float = 0.0
    scenario: str = ""  # the file under experiments/thesis/
    final_epose: float = 0.0  # m, the largest e_pose over the last 10 % of the run
    physical_bound: float | None = None  # m, the RMS e_pose no controller beats here (wmrlab.core.physical_bound)

    @property
    def lost_tracking(self) -> bool:
        """Did not diverge but ends far off the reference (`wmrlab.core.limits.LOST_TRACKING_RULE`)."""
        return not self.diverged and self.final_epose > LOST_TRACKING_EPOSE

    @property
    def tracks(self) -> bool:
        """Survives on the machine: neither diverged nor lost tracking."""
        return not self.diverged and not self.lost_tracking

    def as_dict(self) -> dict:
        return {**asdict(self), "lost_tracking": self.lost_tracking, "tracks": self.tracks}


@dataclass(frozen=True)
class RealisticReproduction:
    """rows: every run of Tables 5.10–5.15 with each gain set; printed_rankings: each table's controllers by
    the thesis's printed e_pose (its continuous, unlimited model)."""

    rate: float
    rows: list[RealisticRow]
    tuned_gains: dict[str, dict[str, float]]
    printed_rankings: dict[str, list[str]] = field(default_factory=dict)

    def ranking(self, table: str, gains: str) -> list[str]:
        """The controllers of a table that track (neither diverged nor lost tracking), best RMS e_pose first."""
        rows = [r for r in self.rows if r.table == table and r.gains == gains and r.tracks]
        return [r.label for r in sorted(rows, key=lambda r: r.rms_epose)]

    def holds(self, table: str, gains: str) -> bool | None:
        """Whether the thesis's ranking of the table holds on the machine: every controller tracks, in the
        printed order. None without the printed ranking or without rows of these gains."""
        printed = self.printed_rankings.get(table)
        if not printed or not any(r.table == table and r.gains == gains for r in self.rows):
            return None
        return self.ranking(table, gains) == printed

    def as_dict(self) -> dict:
        sources = ("thesis", "tuned")
        return {"rate": self.rate, "rows": [r.as_dict() for r in self.rows], "tuned_gains": self.tuned_gains,
                "printed_rankings": self.printed_rankings,
                "rankings": {t: {g: self.ranking(t, g) for g in sources} for t in COMPARISON_TABLES},
                "holds": {t: {g: self.holds(t, g) for g in sources} for t in COMPARISON_TABLES}}


def on_the_machine(spec: ScenarioSpec, rate: float, gains: dict[str, float] | None = None) -> ScenarioSpec:
    """`spec` on the thesis robot with its DC motors and the controller at `rate`."""
    data = spec.model_dump(mode="json", exclude={"robot_preset"})
    data.update(robot="thesis", actuator={"type": "dc_motor"}, control={"rate": rate})
    if gains is not None:
        data["gains"] = gains
    return ScenarioSpec.parse(data)


def tune_for_the_machine(controller: str, rate: float, directory: Path | None = None) -> dict[str, float]:
    """Gains of `controller` tuned by `experiments/tuning/machine/<controller>.toml` at the controller `rate`."""
    directory = directory or experiments_dir() / "tuning" / "machine"
    data = load_document(directory / f"{controller}.toml")
    data["scenario"] = {**data["scenario"], "control": {"rate": rate}}
    return dict(run_tuning(TuningSpec.parse(data, base_dir=directory)).best_gains)


def printed_ranking(entries: list[dict], specs: dict[str, ScenarioSpec]) -> list[str]:
    """The controllers of one printed table, best printed RMS e_pose (its 4th value) first."""
    ordered = sorted(entries, key=lambda e: e["thesis"][3])
    return [CONTROLLER_LABELS[specs[e["scenario"]].controller] for e in ordered]


def comparison_entries(directory: Path | None = None) -> tuple[list[dict], dict[str, ScenarioSpec]]:
    """The rows of Tables 5.10–5.15 in `experiments/thesis/tables.toml` and their scenarios by file name."""
    directory = directory or experiments_dir() / "thesis"
    entries = [e for e in load_document(directory / "tables.toml")["row"] if e["table"] in COMPARISON_TABLES]
    return entries, {e["scenario"]: load_scenario(directory / e["scenario"]) for e in entries}


def comparison_runs(entries: list[dict], specs: dict[str, ScenarioSpec], tuned: dict[str, dict[str, float]]):
    """(entry, scenario, "thesis" or "tuned", gains or None) of every comparison run: each row with the thesis's
    gains, then with its controller's tuned gains where `tuned` has them."""
    for entry in entries:
        spec = specs[entry["scenario"]]
        for source, gains in (("thesis", None), ("tuned", tuned.get(spec.controller))):
            if source == "thesis" or gains is not None:
                yield entry, spec, source, gains


def reproduce_realistic(rate: float = DEFAULT_RATE, tune: bool = True,
                        directory: Path | None = None) -> RealisticReproduction:
    """Every run of Tables 5.10–5.15 on the machine, with the thesis's gains and (when `tune`) tuned ones."""
    entries, specs = comparison_entries(directory)
    controllers = sorted({s.controller for s in specs.values()})
    tuned = {c: tune_for_the_machine(c, rate) for c in controllers} if tune else {}
    printed = {t: printed_ranking([e for e in entries if e["table"] == t], specs) for t in COMPARISON_TABLES}
    rows = []
    for entry, spec, source, gains in comparison_runs(entries, specs, tuned):
        setup = on_the_machine(spec, rate, gains).to_setup()
        metrics = simulate(setup).metrics
        rows.append(RealisticRow(
            table=entry["table"], controller=spec.controller, label=CONTROLLER_LABELS[spec.controller],
            trajectory=spec.trajectory.type, initial_pose=list(spec.initial_pose), gains=source,
            rms_epose=metrics.rms_epose, diverged=metrics.diverged, diverged_at=metrics.diverged_at,
            peak_current=metrics.peak_current, electrical_energy=metrics.electrical_energy,
            torque_limit_time=metrics.torque_limit_time, current_limit_time=metrics.current_limit_time,
            rms_ex=metrics.rms_ex, rms_ey=metrics.rms_ey, rms_eth=metrics.rms_eth,
            peak_voltage=metrics.peak_voltage, voltage_limit_time=metrics.voltage_limit_time,
            scenario=entry["scenario"], final_epose=metrics.final_epose,
            physical_bound=physical_bound(setup).rms_epose))
    return RealisticReproduction(rate=rate, rows=rows, tuned_gains=tuned, printed_rankings=printed)
