"""Comparison, gain, tuning-history and time-series tables for papers and MATLAB, with no SQL or HTTP.

    from wmrlab.reports import ComparedRun, comparison_tables, render
    text = render(comparison_tables(runs, metrics="rms", group_by="scenario"), "latex", precision=4)

Builders (`comparison`, `gains`, `history`, `reproduction`) make format-neutral `Table`s from plain records;
`render` prints them as CSV, Markdown, LaTeX or JSON; `timeseries` and `mat` export one run's signals.
The records come from the caller (the storage layer's `selection` reads them for the CLI, the API and the
notebook); no module here talks to storage. `figures` defines every figure the dashboard draws and the exports render.
"""

from wmrlab.reports.compared_run import ComparedRun
from wmrlab.reports.comparison import comparison_table, comparison_tables, situation_key
from wmrlab.reports.gains import GainSet, gains_table, gains_tables
from wmrlab.reports.history import history_table
from wmrlab.reports.mat import series_mat
from wmrlab.reports.reduction import reduction
from wmrlab.reports.render import MEDIA_TYPES, SUFFIXES, TABLE_FORMATS, render
from wmrlab.reports.table_model import Column, Row, Table
from wmrlab.reports.timeseries import TIMESERIES_FORMATS, ChannelSeries, series_csv, series_json

__all__ = [
    "Column", "GainSet", "MEDIA_TYPES", "Row", "ChannelSeries", "ComparedRun", "SUFFIXES", "TABLE_FORMATS",
    "TIMESERIES_FORMATS", "Table", "comparison_table", "comparison_tables", "gains_table", "gains_tables",
    "history_table", "reduction", "render", "series_csv", "series_json", "series_mat", "situation_key",
]
