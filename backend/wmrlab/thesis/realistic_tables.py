"""The realistic reproduction (`wmrlab.thesis.realistic`) as format-neutral tables, rendered by
`wmrlab.reports.render` as CSV, LaTeX, Markdown or JSON — the downloads of the dashboard's /thesis/realistic.

1. For each comparison table (5.10–5.15) in the thesis's layout: its two controllers, each with the thesis's
   and with the machine-tuned gains; whether it tracks, lost tracking or diverged; RMS e_x, e_y, e_θ, e_pose
   of the runs that did not diverge (a diverged run's metrics cover only its samples before the divergence, so
   they are left empty and the time is given); what the run costs: peak current and voltage, electrical
   energy, the fractions of time each limit is active.
2. The rankings: per table, the thesis's printed order and the order on the machine with each gain set.
3. The tuned gains beside the thesis's.
"""

from __future__ import annotations

from wmrlab.core.gains import CONTROLLER_LABELS, gains_dict, thesis_gains
from wmrlab.core.limits import LOST_TRACKING_RULE
from wmrlab.reports.columns import REALISM_METRICS, RMS_METRICS, metric_column
from wmrlab.reports.describe import format_pose, trajectory_name
from wmrlab.reports.table_model import Column, Row, Table
from wmrlab.thesis.realistic import COMPARISON_TABLES, RealisticReproduction, RealisticRow
from wmrlab.thesis.realistic_engine import ENGINE_ROBOTS

_GAIN_SETS = {"thesis": "thesis's GA gains", "tuned": "tuned for the machine"}
_SITUATION = (Column("controller", "controller", kind="text"), Column("gains", "gains", kind="text"),
              Column("status", "status", kind="text"))


def _status(row: RealisticRow) -> str:
    if row.diverged:
        return f"diverged at {row.diverged_at:g} s"
    return "lost tracking" if row.lost_tracking else "tracks"


def _rms_column(key: str) -> Column:
    column = metric_column(key)  # best marked among the runs that track (the diverged ones are empty)
    return Column(column.key, f"RMS {column.title}", column.unit, best="min",
                  latex_title=f"RMS {column.latex_title}" if column.latex_title else None)


def _cost_column(key: str) -> Column:
    column = metric_column(key)  # not ranked: a cost, not a quality
    return Column(column.key, column.title, column.unit, latex_title=column.latex_title)


def comparison_on_the_machine(result: RealisticReproduction, table: str, engine_cells=None) -> Table:
    """Table `table` on the machine; with `engine_cells` (`realistic_engine.mujoco_columns`), a column per
    robot in MuJoCo: RMS e_pose, or how the run ended."""
    rows = [r for r in result.rows if r.table == table]
    first = rows[0]
    columns = (*_SITUATION, *(_rms_column(k) for k in RMS_METRICS), *(_cost_column(k) for k in REALISM_METRICS))
    in_mujoco = {(c.table, c.controller, c.gains, c.robot): c.status for c in engine_cells or []}
    if engine_cells:
        columns += tuple(Column(f"mujoco_{robot}", f"MuJoCo: {label}", kind="text")
                         for robot, label in ENGINE_ROBOTS.items())
    cells = []
    for r in rows:
        rms = (None,) * len(RMS_METRICS) if r.diverged else tuple(getattr(r, k) for k in RMS_METRICS)
        costs = tuple(getattr(r, k) for k in REALISM_METRICS)
        engines = tuple(in_mujoco.get((r.table, r.controller, r.gains, robot), "—")
                        for robot in ENGINE_ROBOTS) if engine_cells else ()
        cells.append(Row((r.label, _GAIN_SETS[r.gains], _status(r), *rms, *costs, *engines),
                         meta={"controller": r.controller, "gains": r.gains, "scenario": r.scenario}))
    caption = (f"Table {table} on the machine: {' and '.join(dict.fromkeys(r.label for r in rows))}, "
               f"{trajectory_name(first.trajectory)} trajectory from {format_pose(first.initial_pose)}, on the "
               f"thesis robot with Table 3.1's DC motors and the controller at {result.rate:g} Hz")
    return Table(key=f"realistic-{table}", caption=caption, columns=columns, rows=tuple(cells),
                 label=f"realistic-{table.replace('.', '-')}",
                 notes=("Diverged runs leave the RMS columns empty: their metrics cover only the samples before "
                        f"the divergence. {LOST_TRACKING_RULE[0].upper()}{LOST_TRACKING_RULE[1:]}.",))


def _ranking_text(labels: list[str]) -> str:
    return " < ".join(labels) if labels else "none tracks"


def _holds_text(value: bool | None) -> str:
    return "—" if value is None else "holds" if value else "changes"


def rankings_table(result: RealisticReproduction) -> Table:
    columns = (Column("table", "table", kind="text"), Column("printed", "thesis (printed)", kind="text"),
               Column("thesis_gains", "thesis gains", kind="text"), Column("thesis_holds", "", kind="text"),
               Column("tuned_gains", "tuned gains", kind="text"), Column("tuned_holds", "", kind="text"))
    rows = tuple(Row((t, _ranking_text(result.printed_rankings.get(t, [])),
                      _ranking_text(result.ranking(t, "thesis")), _holds_text(result.holds(t, "thesis")),
                      _ranking_text(result.ranking(t, "tuned")), _holds_text(result.holds(t, "tuned"))))
                 for t in COMPARISON_TABLES)
    return Table(key="realistic-rankings", caption=f"Ranking by RMS e_pose of the controllers that track, best "
                 f"first, at {result.rate:g} Hz on the machine, against the thesis's printed ranking",
                 columns=columns, rows=rows, label="realistic-rankings")


def tuned_gains_table(result: RealisticReproduction) -> Table:
    controllers = list(result.tuned_gains)
    names = list(dict.fromkeys(n for c in controllers for n in result.tuned_gains[c]))
    thesis = {c: gains_dict(thesis_gains(c)) for c in controllers}
    columns = [Column("gain", "gain", kind="text")]
    for c in controllers:
        columns += [Column(f"{c}_tuned", f"{CONTROLLER_LABELS[c]} tuned"),
                    Column(f"{c}_thesis", f"{CONTROLLER_LABELS[c]} thesis")]
    rows = tuple(Row((name, *(v for c in controllers
                              for v in (result.tuned_gains[c].get(name), thesis[c].get(name)))))
                 for name in names)
    return Table(key="realistic-gains", caption=f"Gains tuned for the machine at {result.rate:g} Hz (the "
                 "thesis's GA budget) beside the thesis's GA gains (Tables 5.1, 5.2, 5.9)", columns=tuple(columns),
                 rows=rows, label="realistic-gains")


def realistic_tables(result: RealisticReproduction, engine_cells=None) -> list[Table]:
    tables = [comparison_on_the_machine(result, t, engine_cells) for t in COMPARISON_TABLES
              if any(r.table == t for r in result.rows)]
    tables.append(rankings_table(result))
    if result.tuned_gains:
        tables.append(tuned_gains_table(result))
    return tables
