"""Gain tables in each controller's registered layout (for the thesis's: Tables 5.1, 5.2, 5.9), with the objective.

The column groups, their order, the symbols and the caption come from the controller registry
(`Controller.gains_table`, `Gain.symbol`); every table ends with the GA objective (ITAE). Several gain sets of one controller are rows
of one table; gain sets of different controllers make one table each, in order of first appearance.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

from wmrlab.core import controllers
from wmrlab.errors import SpecError
from wmrlab.records.tunings import TuningRecord
from wmrlab.reports.compared_run import ComparedRun
from wmrlab.reports.comparison import run_labels
from wmrlab.reports.describe import label_key
from wmrlab.reports.table_model import Column, Row, Table

def gain_column(controller: str, name: str, group: str = "") -> Column:
    """The column of one gain, titled by its registry symbol (`Kp1`, `$K_{p1}$`)."""
    gain = controllers.get(controller).gain(name)
    return Column(name, gain.title, latex_title=f"${gain.symbol}$", group=group)


@dataclass(frozen=True)
class GainSet:
    """One controller's gains with the objective it reached (None when unknown) and a row label."""

    label: str
    controller: str
    gains: Mapping[str, float]
    objective: float | None = None
    objective_name: str = "ITAE"
    meta: Mapping = field(default_factory=dict)


def gains_tables(sets: Sequence[GainSet], caption_suffix: str = "") -> list[Table]:
    if not sets:
        raise SpecError("gains", [], "a gain table needs at least one gain set")
    by_controller: dict[str, list[GainSet]] = {}
    for gain_set in sets:
        controllers.get(gain_set.controller)
        by_controller.setdefault(gain_set.controller, []).append(gain_set)
    return [gains_table(members, caption_suffix) for members in by_controller.values()]


def gains_table(sets: Sequence[GainSet], caption_suffix: str = "") -> Table:
    """One controller's gain sets; the objective column is marked best (lowest) across rows."""
    controller = sets[0].controller
    if any(s.controller != controller for s in sets):
        raise SpecError("controller", sorted({s.controller for s in sets}), "one gain table holds one controller")
    spec = controllers.get(controller)
    names = [n for _, group in spec.table_groups for n in group]
    columns = [Column("label", "Gains", kind="text")]
    for group, members in spec.table_groups:
        columns += [gain_column(controller, n, group) for n in members]
    objective = sets[0].objective_name
    columns.append(Column("objective", objective, best="min"))
    rows = []
    for s in sets:
        unknown = set(s.gains) - set(names)
        if unknown:
            raise SpecError(f"gains.{sorted(unknown)[0]}", s.gains[sorted(unknown)[0]],
                            f"unknown gain for {controller}; allowed: {', '.join(spec.gain_names)}")
        cells = (s.label,) + tuple(s.gains.get(n) for n in names) + (s.objective,)
        rows.append(Row(cells, meta=dict(s.meta)))
    caption = f"{spec.table_caption} ({spec.label})" if spec.gains_caption else spec.table_caption
    caption += f", {caption_suffix}" if caption_suffix else ""
    key = label_key(f"gains-{controller}")
    return Table(key=key, caption=caption, columns=tuple(columns), rows=tuple(rows), label=key)


OBJECTIVE_TITLES = {"itae": "ITAE", "iae": "IAE", "ise": "ISE", "rms_epose": "RMS e_pose"}


def tuning_gain_set(record: TuningRecord) -> GainSet:
    """A tuning's best gains with the objective they reached."""
    if not record.best_gains:
        raise SpecError("tuning", record.id, "this tuning has no best gains yet")
    objective = str(record.spec.get("objective", "itae"))
    return GainSet(label=f"tuning {record.id}", controller=record.controller, gains=record.best_gains,
                   objective=record.best_objective, objective_name=OBJECTIVE_TITLES.get(objective, objective),
                   meta={"tuning_id": record.id})


def run_gain_sets(runs: Sequence[ComparedRun], objective: str = "itae") -> list[GainSet]:
    """The gains of runs, each with its own value of `objective` (ITAE by default, as Tables 5.1, 5.2,
    5.9)."""
    return [GainSet(label=label, controller=run.controller, gains=run.gains,
                    objective=run.metrics.get(objective), objective_name=OBJECTIVE_TITLES.get(objective, objective),
                    meta={"run_id": run.id})
            for run, label in zip(runs, run_labels(runs))]
