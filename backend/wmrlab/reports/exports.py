"""The four exports of stored results — tables, gains, time series, tuning history — as bytes with their media
type and a download name, computed from the records they are handed (read by the storage layer's `selection`).
`wmrlab export --db` and the REST routes both call these, so the same request gives the same bytes whichever
way it is made.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass

from wmrlab.errors import SpecError
from wmrlab.records.runs import RunRecord
from wmrlab.records.selection import RunSelection
from wmrlab.records.tunings import TuningRecord
from wmrlab.reports.columns import metric_keys
from wmrlab.reports.compared_run import ComparedRun
from wmrlab.reports.comparison import REDUCTION_MODES, comparison_tables
from wmrlab.reports.gains import gains_tables, run_gain_sets, tuning_gain_set
from wmrlab.reports.history import history_table
from wmrlab.reports.mat import series_mat
from wmrlab.reports.render import MEDIA_TYPES, SUFFIXES, check_table_format, render
from wmrlab.reports.render.cells import check_precision
from wmrlab.reports.timeseries import ChannelSeries, check_timeseries_format, series_csv, series_json

LABEL_BY = ("auto", "controller", "name")
GROUP_BY = ("scenario",)


@dataclass(frozen=True)
class Export:
    content: bytes
    media_type: str
    filename: str

    @property
    def text(self) -> str:
        return self.content.decode("utf-8")


def download_name(stem: str, suffix: str) -> str:
    name = re.sub(r"[^A-Za-z0-9]+", "-", stem).strip("-").lower()[:100]  # safe in a header and on any disk
    return f"wmrlab-{name}{suffix}"


def _export(text: str | bytes, fmt: str, stem: str) -> Export:
    data = text.encode("utf-8") if isinstance(text, str) else text
    return Export(data, MEDIA_TYPES[fmt], download_name(stem, SUFFIXES[fmt]))


def selection_stem(selection: RunSelection) -> str:
    if selection.runs:
        parts = ["runs", *map(str, selection.runs[:8])] + (["etc"] if len(selection.runs) > 8 else [])
    else:
        parts = []
    if selection.job is not None:
        parts += ["job", str(selection.job)]
    if selection.tag is not None:
        parts += ["tag", selection.tag]
    if selection.scenario is not None:
        parts += ["scenario", selection.scenario[:12]]
    return "-".join(parts)


def _choice(field: str, value: str | None, allowed: tuple[str, ...]) -> str | None:
    if value is not None and value not in allowed:
        raise SpecError(field, value, f"allowed: {', '.join(allowed)}")
    return value


def compared(runs: Sequence[ComparedRun | RunRecord]) -> list[ComparedRun]:
    """Stored runs' records (or runs already compared) as the comparison reads them."""
    return [r if isinstance(r, ComparedRun) else ComparedRun.of(r) for r in runs]


def export_tables(runs: Sequence[ComparedRun | RunRecord], selection: RunSelection, *,
                  metrics: str | None = None, group_by: str | None = None, reduction: str = "auto",
                  label_by: str = "auto", fmt: str = "markdown", precision: int = 4) -> Export:
    """Comparison tables of the runs handed (rows = runs, columns = metrics, a reduction row), read by
    `db.selection.select_records`; `selection` names the file."""
    check_table_format(fmt)
    check_precision(precision)
    _choice("group_by", group_by, GROUP_BY)
    _choice("reduction", reduction, REDUCTION_MODES)
    _choice("label_by", label_by, LABEL_BY)
    tables = comparison_tables(compared(runs), metrics, group_by=group_by, reduction=reduction,
                               label_by=label_by)
    return _export(render(tables, fmt, precision), fmt, "compare-" + selection_stem(selection))


def export_gains(tuning: TuningRecord | None, runs: Sequence[ComparedRun | RunRecord],
                 selection: RunSelection, *, objective: str = "itae", fmt: str = "markdown",
                 precision: int = 4) -> Export:
    """Gain tables (Tables 5.1, 5.2, 5.9): the tuning's best gains and objective when a tuning record is
    handed, else the gains of the runs, each with its value of `objective` (both read by
    `db.selection.gain_records`)."""
    check_table_format(fmt)
    check_precision(precision)
    _choice("objective", objective, metric_keys())
    if tuning is not None:
        sets, stem = [tuning_gain_set(tuning)], f"gains-tuning-{tuning.id}"
    else:
        sets, stem = run_gain_sets(compared(runs), objective), "gains-" + selection_stem(selection)
    return _export(render(gains_tables(sets), fmt, precision), fmt, stem)


def export_history(record: TuningRecord, *, fmt: str = "csv", precision: int = 4) -> Export:
    """A tuning's per-generation history, from its record (read by `db.selection.tuning_for`)."""
    check_table_format(fmt)
    check_precision(precision)
    objective = str(record.spec.get("objective", "itae"))
    entries = [g.as_dict() for g in record.history]
    table = history_table(entries, record.controller, objective, tuning_id=record.id)
    return _export(render(table, fmt, precision), fmt, f"tuning-{record.id}-history")


def export_timeseries(series: ChannelSeries, *, fmt: str = "csv", channels: str | None = None,
                      precision: int | None = None) -> Export:
    """One run's signals at full resolution (read by `selection.run_series`): CSV, JSON or MATLAB .mat (see
    `wmrlab.reports.mat`)."""
    check_timeseries_format(fmt)
    if precision is not None:
        check_precision(precision)
    series = series.select(channels)
    stem = f"run-{series.run['id']}-timeseries"
    if fmt == "mat":
        return _export(series_mat(series), fmt, stem)
    text = series_csv(series, precision) if fmt == "csv" else series_json(series, precision)
    return _export(text, fmt, stem)
