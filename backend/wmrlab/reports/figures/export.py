"""`wmrlab export figure` and `GET /api/export/figure`: figures of stored runs, of a tuning (convergence,
Pareto front) or of a campaign as SVG, PDF, PNG or the Plotly JSON the dashboard draws; several kinds come as
one .zip."""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping, Sequence
from typing import Any

from wmrlab.errors import SpecError
from wmrlab.records.campaigns import CampaignRecord
from wmrlab.records.runs import StoredRun
from wmrlab.records.selection import RunSelection
from wmrlab.records.tunings import TuningRecord
from wmrlab.reports.campaign_exports import campaign_summary
from wmrlab.reports.exports import Export, download_name, selection_stem
from wmrlab.reports.figures.campaign_catalog import CampaignLook, figures_reading_rows
from wmrlab.reports.figures.catalog import (KINDS, RUN_KINDS, TUNING_KINDS, check_kinds, run_figures,
                                            tuning_figures)
from wmrlab.reports.figures.compare import Figure
from wmrlab.reports.figures.render import MEDIA_TYPES, FigureSize, check_figure_format, render_figures, zip_figures
from wmrlab.reports.figures.window import TimeWindow
from wmrlab.reports.campaign_exports import ReadRows

UNTITLED_TOP = 12  # px above the plot of a figure without a title (the legend sits below it)


def export_figure(runs: Iterable[StoredRun], tuning: TuningRecord | None, selection: RunSelection, *,
                  kinds: Sequence[str] | str = "path", fmt: str = "svg", size: FigureSize = FigureSize(),
                  window: TimeWindow = TimeWindow(), group: str | None = None) -> Export:
    """One figure as one file; several kinds (or `all`) as a .zip of one file per kind: of the tuning's record
    when one is handed (its convergence, and its Pareto front after NSGA-II), else of the runs (read by the
    storage layer's `selection.figure_records`; `selection` names the file); `group` as in `run_figures` (the
    time figures as group mean ± 1σ). The time figures keep `window`; the path spans the whole run, and in
    SVG, PDF and PNG it has no title (the paper's caption says what it shows; JSON keeps the page's)."""
    check_figure_format(fmt)
    wanted = check_kinds(kinds, KINDS)
    if tuning is not None:
        if wanted != list(KINDS) and not set(wanted) <= set(TUNING_KINDS):
            raise SpecError("kind", ",".join(wanted), f"a tuning's figures: {', '.join(TUNING_KINDS)} or all")
        figures = tuning_figures(tuning, "all" if wanted == list(KINDS) else wanted)
        stem = f"tuning-{tuning.id}"
    else:
        tuning_kinds = [k for k in wanted if k in TUNING_KINDS]
        if tuning_kinds and wanted != list(KINDS):
            raise SpecError("kind", tuning_kinds[0],
                            f"the {tuning_kinds[0]} figure is a tuning's: name it with tuning")
        figures = run_figures(runs, [k for k in wanted if k in RUN_KINDS], window, group=group,
                              path_window=TimeWindow())
        if "path" in figures and fmt != "json":
            figures["path"] = untitled(figures["path"])
        if kinds == "all":  # every figure of the view: the motors' one only when a run has DC motors
            figures = {k: f for k, f in figures.items() if k != "machine" or f["data"]}
        stem = selection_stem(selection)
    return figure_files(figures, stem, fmt, size)


def untitled(figure: Figure) -> Figure:
    """The figure without its title, and without the room above the plot kept for it."""
    layout = {k: v for k, v in figure["layout"].items() if k != "title"}
    layout["margin"] = {**layout.get("margin", {}), "t": UNTITLED_TOP}
    return {**figure, "layout": layout}


def export_campaign_figure(record: CampaignRecord, read_rows: ReadRows | None,
                           read_samples: Callable[[int], Sequence[Mapping[str, Any]]], *,
                           kinds: Sequence[str] | str = "all", metric: str | None = None,
                           look: CampaignLook = CampaignLook(), fmt: str = "svg",
                           size: FigureSize = FigureSize()) -> Export:
    """A campaign's figures (`campaign_catalog`) of `metric` as one file, or several as a .zip; `read_rows()`
    gives its result rows (read for another metric only), `read_samples(limit)` its first sample rows (read
    for the scatter panels only)."""
    check_figure_format(fmt)
    summary = campaign_summary(record, read_rows, metric)
    figures, _ = figures_reading_rows(record.layout, summary, read_samples, kinds, look)
    return figure_files(figures, f"campaign-{record.id}", fmt, size)


def figure_files(figures: Mapping[str, Figure], stem: str, fmt: str, size: FigureSize) -> Export:
    """One figure as `<kind>-<stem>.<fmt>`, several as `figures-<stem>.zip`."""
    files = render_figures(dict(figures), fmt, size)
    if len(files) == 1:
        (kind, data), = files.items()
        return Export(data, MEDIA_TYPES[fmt], download_name(f"{kind}-{stem}", f".{fmt}"))
    named = {download_name(f"{kind}-{stem}", f".{fmt}"): data for kind, data in files.items()}
    return Export(zip_figures(named), MEDIA_TYPES["zip"], download_name(f"figures-{stem}", ".zip"))
