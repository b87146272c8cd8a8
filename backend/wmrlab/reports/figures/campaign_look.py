"""What every campaign figure shares: a colour and dash per controller slot, and the titles of a metric (its
label and unit from `core.metric_definitions`) and of a varied quantity (its unit from the campaign's
summary)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from wmrlab.core.metric_definitions import METRIC_DEFINITIONS
from wmrlab.reports.figures.style import DASHES, controller_colour, plotly_text

# The statistics of a summary's points, as a title or a hover text names them.
STAT_NAMES = {"mean": "mean", "p5": "5th percentile", "p25": "25th percentile", "p50": "median",
              "p75": "75th percentile", "p95": "95th percentile", "max": "maximum"}
FIGURE_MARGIN = {"l": 70, "r": 16, "t": 60, "b": 48}


@dataclass(frozen=True)
class SlotStyle:
    """One controller entry of a campaign: its label (Plotly-safe), controller, colour and dash."""

    label: str
    controller: str
    colour: str
    dash: str


def slot_styles(labels: Sequence[str], controllers: Sequence[str]) -> list[SlotStyle]:
    """Each slot its controller's colour and, for each repeat of that controller, the next dash."""
    seen: dict[str, int] = {}
    out = []
    for label, controller in zip(labels, controllers):
        index = seen.get(controller, 0)
        seen[controller] = index + 1
        out.append(SlotStyle(plotly_text(label), controller, controller_colour(controller),
                             DASHES[index % len(DASHES)]))
    return out


def campaign_styles(layout: Mapping[str, Any] | None, summary: Mapping[str, Any]) -> list[SlotStyle]:
    """The slots' styles from the campaign's layout (labels, controllers), else from its summary."""
    layout = layout or {}
    entries = summary.get("controllers") or []
    labels = layout.get("labels") or [c["label"] for c in entries]
    controllers = layout.get("controllers") or [c["controller"] for c in entries]
    return slot_styles(labels, controllers)


def metric_label(metric: str) -> str:
    definition = METRIC_DEFINITIONS.get(metric)
    return definition.label if definition else metric


def metric_unit(metric: str) -> str:
    definition = METRIC_DEFINITIONS.get(metric)
    return definition.unit if definition else ""


def metric_title(metric: str) -> str:
    """`RMS e_pose [m]`; a metric without a unit by its label alone."""
    unit = metric_unit(metric)
    return f"{metric_label(metric)} [{unit}]" if unit else metric_label(metric)


def quantity_title(name: str, quantities: Sequence[Mapping[str, Any]] | None) -> str:
    """A varied quantity with its unit, as the summary's `quantities` state it: `mass [kg]`."""
    unit = next((q.get("unit") for q in quantities or () if q.get("name") == name), None)
    return f"{name} [{unit}]" if unit else name


def rgba(colour: str, alpha: float) -> str:
    """`#rrggbb` at opacity `alpha`, for a band's or a box's fill."""
    n = int(colour[1:], 16)
    return f"rgba({(n >> 16) & 255}, {(n >> 8) & 255}, {n & 255}, {alpha:g})"


def heading(text: str) -> dict[str, Any]:
    return {"text": text, "x": 0.02, "font": {"size": 13}}
