"""`wmrlab export figure` and `GET /api/export/figure`: figures of stored runs (or a tuning's convergence) as
SVG, PDF, PNG or the Plotly JSON the dashboard draws; several kinds at once come as one .zip."""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from wmrlab.db.records import TuningRecord
from wmrlab.errors import SpecError
from wmrlab.reports.exports import Export, download_name, selection_stem
from wmrlab.reports.figures.catalog import KINDS, RUN_KINDS, check_kinds, run_figures, tuning_figure
from wmrlab.reports.figures.render import MEDIA_TYPES, FigureSize, check_figure_format, render_figures, zip_figures
from wmrlab.reports.figures.window import TimeWindow
from wmrlab.reports.selection import RunSelection, StoredRun


def export_figure(runs: Iterable[StoredRun], tuning: TuningRecord | None, selection: RunSelection, *,
                  kinds: Sequence[str] | str = "path", fmt: str = "svg", size: FigureSize = FigureSize(),
                  window: TimeWindow = TimeWindow(), group: str | None = None) -> Export:
    """One figure as one file; several kinds (or `all`) as a .zip of one file per kind: of the tuning's record
    when one is handed, else of the runs (read by `selection.figure_records`; `selection` names the file);
    `group` as in `run_figures` (the time figures as group mean ± 1σ)."""
    check_figure_format(fmt)
    wanted = check_kinds(kinds, KINDS)
    if tuning is not None:
        if wanted != ["convergence"] and wanted != list(KINDS):
            raise SpecError("kind", ",".join(wanted), "a tuning has one figure: convergence")
        figures = {"convergence": tuning_figure(tuning)}
        stem = f"tuning-{tuning.id}"
    else:
        if "convergence" in wanted and wanted != list(KINDS):
            raise SpecError("kind", "convergence", "the convergence figure is a tuning's: name it with tuning")
        figures = run_figures(runs, [k for k in wanted if k in RUN_KINDS], window, group=group)
        if kinds == "all":  # every figure of the view: the motors' one only when a run has DC motors
            figures = {k: f for k, f in figures.items() if k != "machine" or f["data"]}
        stem = selection_stem(selection)
    files = render_figures(figures, fmt, size)
    if len(files) == 1:
        (kind, data), = files.items()
        return Export(data, MEDIA_TYPES[fmt], download_name(f"{kind}-{stem}", f".{fmt}"))
    named = {download_name(f"{kind}-{stem}", f".{fmt}"): data for kind, data in files.items()}
    return Export(zip_figures(named), MEDIA_TYPES["zip"], download_name(f"figures-{stem}", ".zip"))
