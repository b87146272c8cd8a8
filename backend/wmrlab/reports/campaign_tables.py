"""A campaign's summary and samples as format-neutral tables (`wmrlab.reports`), for CSV, LaTeX, Markdown, JSON.

Built from plain data — a summary (`statistics.summarise`) and sample rows (`ResultArrays.rows()`) — so a
campaign just run, one read from a result file and one stored by the service print the same.

- `summary`: per controller, the metric's mean, std, percentiles and worst case, and the fraction diverged;
  with the realism layers also the largest peak current and voltage, the mean electrical energy and the mean
  fractions of the time the current and voltage limits are active;
- `band`: per controller, the swept value at which the metric leaves the band (1-D sweeps);
- `points`: per grid point, the metric's statistic for each controller (sweeps and grids);
- `samples`: every sample's parameters and every controller's metrics on it.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from typing import Any

from wmrlab.campaigns.quantities import QUANTITIES
from wmrlab.core.limits import LOST_TRACKING_RULE
from wmrlab.errors import SpecError
from wmrlab.reports.columns import metric_column, metric_keys, with_realism
from wmrlab.reports.describe import label_key
from wmrlab.reports.table_model import Column, Row, Table

TABLES = ("summary", "band", "points", "samples")
_STATS = (("mean", "mean"), ("std", "std"), ("p5", "5 %"), ("p25", "25 %"), ("p50", "median"), ("p75", "75 %"),
          ("p95", "95 %"), ("max", "max"))
# With the realism layers the summary also shows what the machine costs (over the runs that did not diverge).
_COSTS = (("peak_current", "max", "max"), ("peak_voltage", "max", "max"), ("electrical_energy", "mean", "mean"),
          ("current_limit_time", "mean", "mean"), ("voltage_limit_time", "mean", "mean"))
_POINT_STATISTICS = ("mean", "std", "min", "p5", "p25", "p50", "p75", "p95", "max")


def _metric_title(metric: str) -> tuple[str, str]:
    column = metric_column(metric)
    return column.title, column.unit


def _quantity_column(name: str) -> Column:
    return Column(name, name, QUANTITIES[name].unit)


def summary_table(summary: Mapping[str, Any], name: str | None = None) -> Table:
    metric = summary["metric"]
    title, unit = _metric_title(metric)
    columns = [Column("controller", "controller", kind="text"), Column("samples", "samples", kind="integer"),
               Column("diverged", "diverged", kind="percent"),
               Column("lost_tracking", "lost tracking", kind="percent")]
    columns += [Column(key, f"{heading} {title}", unit, best="min" if key != "std" else None)
                for key, heading in _STATS]
    costs = _COSTS if any("peak_current" in e["statistics"] for e in summary["controllers"]) else ()
    columns += [Column(f"{stat}_{key}", f"{heading} {metric_column(key).title}", metric_column(key).unit)
                for key, stat, heading in costs]
    rows = []
    for entry in summary["controllers"]:
        stats = entry["statistics"].get(metric) or {}
        cost_cells = tuple((entry["statistics"].get(key) or {}).get(stat) for key, stat, _ in costs)
        rows.append(Row((entry["label"], entry["count"], 100.0 * entry["diverged"],
                         100.0 * entry.get("lost_tracking", 0.0), *(stats.get(key) for key, _ in _STATS),
                         *cost_cells), meta={"controller": entry["controller"]}))
    caption = f"{name + ': ' if name else ''}{title} over {summary['samples']} samples per controller " \
              f"(statistics of the runs that did not diverge; {LOST_TRACKING_RULE})"
    key = label_key(f"campaign-{name or 'summary'}-{metric}")
    return Table(key=key, caption=caption, columns=tuple(columns), rows=tuple(rows), label=key)


def band_table(summary: Mapping[str, Any], name: str | None = None) -> Table:
    band = summary.get("band")
    if not band:
        raise SpecError("table", "band", "this campaign has no band (a [band] table on a 1-D sweep)")
    quantity = QUANTITIES[band["quantity"]]
    title, unit = _metric_title(band["metric"])
    columns = (Column("controller", "controller", kind="text"),
               Column("leaves_at", f"leaves the band at {quantity.name}", quantity.unit),
               Column("last_inside", "last value inside", quantity.unit),
               Column("limit", f"upper limit of {band['statistic']} {title}", unit))
    rows = tuple(Row((c["label"], c["leaves_at"], c["last_inside"], c["limits"][1]), meta={"controller": c["controller"]})
                 for c in band["controllers"])
    caption = f"{name + ': ' if name else ''}where each controller leaves the band {band['description']}" \
              " (empty: inside over the whole sweep)"
    key = label_key(f"campaign-{name or 'band'}-band")
    return Table(key=key, caption=caption, columns=columns, rows=rows, label=key)


def points_table(summary: Mapping[str, Any], statistic: str = "mean", name: str | None = None) -> Table:
    grid = summary.get("grid")
    if not grid:
        raise SpecError("table", "points", "this campaign has no grid quantity")
    if statistic not in _POINT_STATISTICS:
        raise SpecError("statistic", statistic, f"allowed: {', '.join(_POINT_STATISTICS)}")
    title, unit = _metric_title(summary["metric"])
    columns = [_quantity_column(n) for n in grid["names"]]
    columns += [Column(f"c{i}", p["label"], unit, best="min") for i, p in enumerate(summary["points"])]
    rows = []
    for flat, point in enumerate(_grid_points(grid["values"])):
        cells = tuple(point) + tuple(p[statistic][flat] for p in summary["points"])
        rows.append(Row(cells))
    caption = f"{name + ': ' if name else ''}{statistic} {title} at each grid point"
    key = label_key(f"campaign-{name or 'grid'}-points")
    return Table(key=key, caption=caption, columns=tuple(columns), rows=tuple(rows), label=key)


def samples_table(rows: Iterable[Mapping[str, Any]], names: Sequence[str], metrics: Sequence[str] | None = None,
                  name: str | None = None) -> Table:
    rows = list(rows)
    metrics = tuple(metrics or with_realism(metric_keys(include_realism=False), (r["metrics"] for r in rows)))
    columns = [Column("sample", "sample", kind="integer"), Column("controller", "controller", kind="text")]
    columns += [_quantity_column(n) for n in names]
    columns += [Column(m, metric_column(m).title, metric_column(m).unit) for m in metrics]
    columns += [Column("diverged", "diverged", kind="text")]
    out = []
    for row in rows:
        values = row["metrics"]
        cells = (row["sample"], row["label"], *(row["parameters"].get(n) for n in names),
                 *(values.get(m) for m in metrics), "yes" if values.get("diverged") else "no")
        out.append(Row(cells))
    key = label_key(f"campaign-{name or 'samples'}-samples")
    return Table(key=key, caption=f"{name + ': ' if name else ''}every sample with every controller",
                 columns=tuple(columns), rows=tuple(out), label=key)


def campaign_table(which: str, summary: Mapping[str, Any], rows: Iterable[Mapping[str, Any]] | None = None,
                   name: str | None = None, statistic: str = "mean") -> Table:
    """One of TABLES."""
    if which == "summary":
        return summary_table(summary, name)
    if which == "band":
        return band_table(summary, name)
    if which == "points":
        return points_table(summary, statistic, name)
    if which == "samples":
        names = [q["name"] for q in summary["quantities"]]
        return samples_table(rows or [], names, name=name)
    raise SpecError("table", which, f"allowed: {', '.join(TABLES)}")


def _grid_points(values: Sequence[Sequence[float]]) -> list[tuple[float, ...]]:
    """Every grid point in C order (the last axis fastest), as the summary's per-point lists are."""
    points: list[tuple[float, ...]] = [()]
    for axis in values:
        points = [p + (v,) for p in points for v in axis]
    return points


def render_campaign(which: str, summary: Mapping[str, Any], rows: Iterable[Mapping[str, Any]] | None = None, *,
                    fmt: str = "csv", precision: int = 4, name: str | None = None,
                    statistic: str = "mean") -> tuple[bytes, str, str]:
    """One table in one of `wmrlab.reports.TABLE_FORMATS`: (content, media type, download file name)."""
    from wmrlab.reports.render import MEDIA_TYPES, SUFFIXES, check_table_format, render

    check_table_format(fmt)
    text = render(campaign_table(which, summary, rows, name=name, statistic=statistic), fmt, precision)
    stem = label_key(f"campaign-{name or 'result'}-{which}")[:100]
    return text.encode("utf-8"), MEDIA_TYPES[fmt], f"wmrlab-{stem}{SUFFIXES[fmt]}"
