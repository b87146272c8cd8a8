"""A campaign's figures by kind, from its summary (and for `scatter` its sample rows), as the campaign's page
draws them (`GET /api/figures/campaigns/{id}`) and `wmrlab export figure --campaign` writes them."""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from wmrlab.errors import SpecError
from wmrlab.reports.figures.campaign_boxes import box_figure
from wmrlab.reports.figures.campaign_heatmaps import heatmap_figure
from wmrlab.reports.figures.campaign_look import STAT_NAMES, campaign_styles
from wmrlab.reports.figures.campaign_scatter import SCATTER_LIMIT, drawn_quantities, scatter_figure
from wmrlab.reports.figures.campaign_sweep import sweep_figure

CAMPAIGN_KINDS = ("sweep", "heatmap", "box", "scatter")


@dataclass(frozen=True)
class CampaignLook:
    """The page's toggles: the sweep relative to its first point and on a log axis, the heat maps' statistic
    and whether they share one colour scale."""

    relative: bool = False
    log: bool = False
    statistic: str = "mean"
    shared: bool = False

    def __post_init__(self) -> None:
        if self.statistic not in STAT_NAMES:
            raise SpecError("statistic", self.statistic, f"allowed: {', '.join(STAT_NAMES)}")


def campaign_kinds(summary: Mapping[str, Any]) -> list[str]:
    """The figures a campaign has: a sweep of one grid axis, heat maps of two, boxes of random draws (or of a
    grid of more axes, or none), and the scatter panels of its drawn quantities."""
    grid = summary.get("grid")
    axes = len(grid["names"]) if grid else 0
    kinds = ["sweep"] if axes == 1 else ["heatmap"] if axes == 2 else []
    if drawn_quantities(summary) or axes == 0 or axes > 2:
        kinds.append("box")
    if drawn_quantities(summary):
        kinds.append("scatter")
    return kinds


def check_campaign_kinds(kinds: Sequence[str] | str, summary: Mapping[str, Any]) -> list[str]:
    """`sweep,box` or `all` (every figure the campaign has) → the kinds; a kind it lacks is refused by
    name."""
    names = [k.strip() for k in kinds.split(",") if k.strip()] if isinstance(kinds, str) else list(kinds)
    has = campaign_kinds(summary)
    if names == ["all"]:
        return has
    wrong = [k for k in names if k not in has]
    if wrong or not names:
        allowed = f"this campaign's figures: {', '.join(has)} or all"
        raise SpecError("kind", wrong[0] if wrong else "", allowed)
    return list(dict.fromkeys(names))


def campaign_figures(layout: Mapping[str, Any] | None, summary: Mapping[str, Any],
                     rows: Sequence[Mapping[str, Any]] | None = None, kinds: Sequence[str] | str = "all",
                     look: CampaignLook = CampaignLook()) -> dict[str, dict[str, Any]]:
    """The figures of a campaign (its `layout` and the `summary` of the metric wanted); `rows` are its sample
    rows, needed for `scatter` only."""
    styles = campaign_styles(layout, summary)
    builders = {
        "sweep": lambda: sweep_figure(summary, styles, relative=look.relative, log=look.log),
        "heatmap": lambda: heatmap_figure(summary, styles, statistic=look.statistic, shared=look.shared),
        "box": lambda: box_figure(summary, styles),
        "scatter": lambda: scatter_figure(summary, rows or [], styles),
    }
    return {kind: builders[kind]() for kind in check_campaign_kinds(kinds, summary)}


def figures_reading_rows(layout: Mapping[str, Any] | None, summary: Mapping[str, Any],
                         read_rows: Callable[[int], Sequence[Mapping[str, Any]]],
                         kinds: Sequence[str] | str = "all",
                         look: CampaignLook = CampaignLook()) -> tuple[dict[str, dict[str, Any]], int]:
    """`campaign_figures`, the sample rows read (`read_rows(limit)`) only when a scatter figure is wanted:
    (figures by kind, rows drawn)."""
    wanted = check_campaign_kinds(kinds, summary)
    rows = list(read_rows(SCATTER_LIMIT)) if "scatter" in wanted else []
    return campaign_figures(layout, summary, rows, wanted, look), len(rows)
