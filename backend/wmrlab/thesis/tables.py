"""The reproduction reports (`wmrlab reproduce [--tune] --format markdown|latex`) as format-neutral tables,
rendered by `wmrlab.reports.render` like every other export.

With the thesis's gains (`reproduction_tables`):
1. Every row of Tables 5.3–5.15: wmrlab's RMS errors beside the thesis's e_pose and the deviation.
2. For each comparison table (5.10–5.15) the thesis's layout: the two controllers, the best value per
   column, the reduction of the first over the second — and the same reduction computed from the thesis's
   printed values, so that a reader sees both side by side.
3. The headline improvements of e_pose, wmrlab against the thesis.

With tuned gains (`tuned_tables`): the three GA runs' objectives, their gains beside the thesis's, every row
of the tables with the tuned gains beside the thesis's gains and its print, and the headlines of all three.
"""

from __future__ import annotations

from wmrlab.core.gains import CONTROLLER_LABELS, gains_dict, thesis_gains
from wmrlab.reports.columns import RMS_METRICS, metric_column
from wmrlab.reports.compared_run import ComparedRun
from wmrlab.reports.comparison import comparison_table
from wmrlab.reports.describe import format_pose, trajectory_name
from wmrlab.reports.reduction import reduction
from wmrlab.reports.table_model import Column, Row, Table
from wmrlab.thesis.reproduction import ReproducedRow, Reproduction
from wmrlab.thesis.tuned import TunedReproduction

_SITUATION = (Column("table", "table", kind="text"), Column("controller", "controller", kind="text"),
              Column("trajectory", "trajectory", kind="text"), Column("initial_pose", "initial pose", kind="text"))
_THESIS_EPOSE = Column("thesis_epose", "thesis e_pose", "m", latex_title=r"thesis $e_\mathrm{pose}$")


def reproduction_tables(result: Reproduction) -> list[Table]:
    return [_overview(result), *_comparisons(result), _headlines(result)]


def _overview(result: Reproduction) -> Table:
    columns = (*_SITUATION, *(_plain(metric_column(k)) for k in RMS_METRICS), _THESIS_EPOSE,
               Column("deviation", "deviation", kind="percent", signed=True))
    rows = tuple(Row((*_situation(r), r.rms_ex, r.rms_ey, r.rms_eth, r.rms_epose, r.thesis[3],
                      None if r.deviation[3] is None else 100 * r.deviation[3]), meta={"scenario": r.scenario})
                 for r in result.rows)
    return Table(key="reproduction", caption="RMS tracking errors of Tables 5.3–5.15 with the thesis's gains: "
                 "wmrlab beside the thesis's printed e_pose", columns=columns, rows=rows, label="reproduction")


def _situation(row) -> tuple:
    return row.table, row.label, row.trajectory, format_pose(row.initial_pose)


def _plain(column: Column) -> Column:
    """The metric column without best marking (the overview's rows are different scenarios)."""
    return Column(column.key, column.title, column.unit, latex_title=column.latex_title)


def _comparisons(result: Reproduction) -> list[Table]:
    tables: dict[str, list[ReproducedRow]] = {}
    for row in result.rows:
        tables.setdefault(row.table, []).append(row)
    out = []
    for number, rows in tables.items():
        if len(rows) != 2:
            continue
        runs = [ComparedRun(id=None, controller=r.controller, metrics={k: getattr(r, k) for k in RMS_METRICS})
                for r in rows]
        first, second = rows
        caption = (f"Table {number} reproduced: RMS tracking errors of {first.label} and {second.label}, "
                   f"{trajectory_name(first.trajectory)} trajectory from {format_pose(first.initial_pose)}")
        table = comparison_table(runs, RMS_METRICS, reduction="first", caption=caption,
                                 key=f"reproduced-{number}")
        thesis = Row(("reduced by % (the thesis's printed values)",)
                     + tuple(reduction(a, b) for a, b in zip(first.thesis, second.thesis)), kind="reduction",
                     meta={"source": "thesis"})
        out.append(Table(key=table.key, caption=table.caption, columns=table.columns,
                         rows=table.rows + (thesis,), label=table.label))
    return out


def _headlines(result: Reproduction) -> Table:
    columns = (Column("table", "table", kind="text"), Column("comparison", "comparison", kind="text"),
               Column("wmrlab", "wmrlab", kind="percent"), Column("thesis", "thesis", kind="percent"))
    rows = tuple(Row((h.table, h.title, h.ours, h.thesis)) for h in result.headlines)
    return Table(key="headlines", caption="Headline reductions of RMS e_pose, BSC+NPID over the other controller",
                 columns=columns, rows=rows, label="reproduction-headlines")


def tuned_tables(result: TunedReproduction) -> list[Table]:
    return [_objectives(result), _tuned_gains(result), _tuned_rows(result), _tuned_headlines(result)]


def _objectives(result: TunedReproduction) -> Table:
    columns = (Column("controller", "controller", kind="text"), Column("objective", "objective", kind="text"),
               Column("tuned", "tuned"), Column("thesis_gains", "thesis gains"),
               Column("seed", "seed", kind="integer"), Column("stopped_by", "stopped by", kind="text"))
    rows = tuple(Row((CONTROLLER_LABELS[c], r.spec.objective, r.best_objective, result.thesis_objectives[c],
                      r.seed, r.stopped_by), meta={"controller": c}) for c, r in result.results.items())
    return Table(key="tuned-objectives", caption="GA runs with the thesis's settings: the objective on the "
                 "tuning scenario with the tuned gains and with the thesis's gains", columns=columns, rows=rows,
                 label="tuned-objectives")


def _tuned_gains(result: TunedReproduction) -> Table:
    thesis = {c: gains_dict(thesis_gains(c)) for c in result.results}
    names = list(dict.fromkeys(n for r in result.results.values() for n in r.best_gains))
    columns = [Column("gain", "gain", kind="text")]
    for c in result.results:
        label = CONTROLLER_LABELS[c]
        columns += [Column(f"{c}_tuned", f"{label} tuned"), Column(f"{c}_thesis", f"{label} thesis")]
    rows = tuple(Row((name, *(v for c, r in result.results.items()
                              for v in (r.best_gains.get(name), thesis[c].get(name)))))
                 for name in names)
    return Table(key="tuned-gains", caption="Tuned gains beside the thesis's GA gains (Tables 5.1, 5.2, 5.9)",
                 columns=tuple(columns), rows=rows, label="tuned-gains")


def _tuned_rows(result: TunedReproduction) -> Table:
    epose = metric_column("rms_epose")
    columns = (*_SITUATION, *(_plain(metric_column(k)) for k in RMS_METRICS),
               Column("thesis_gains_epose", f"{epose.title} thesis gains", "m",
                      latex_title=f"{epose.latex_title} thesis gains"), _THESIS_EPOSE)
    rows = tuple(Row((*_situation(r), *r.tuned, r.thesis_gains[3], r.thesis[3]), meta={"scenario": r.scenario})
                 for r in result.rows)
    return Table(key="reproduction-tuned", caption="RMS errors of Tables 5.3–5.15 with the tuned gains (e_x … "
                 "e_pose) beside the thesis's gains and its printed values", columns=columns, rows=rows,
                 label="reproduction-tuned")


def _tuned_headlines(result: TunedReproduction) -> Table:
    columns = (Column("table", "table", kind="text"), Column("comparison", "comparison", kind="text"),
               Column("tuned", "tuned", kind="percent"), Column("thesis_gains", "thesis gains", kind="percent"),
               Column("thesis", "thesis", kind="percent"))
    rows = tuple(Row((h.table, h.title, h.tuned, h.thesis_gains, h.thesis)) for h in result.headlines)
    return Table(key="headlines-tuned", caption="Headline reductions of RMS e_pose with the tuned gains, beside "
                 "the thesis's gains and its printed values", columns=columns, rows=rows,
                 label="reproduction-headlines-tuned")
