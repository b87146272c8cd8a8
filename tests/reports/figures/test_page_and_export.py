"""A figure exported from the command line (`wmrlab export figure --format json`) and the same figure as the
dashboard draws it (the API routes its pages call: /api/figures, /api/figures/tunings/{id}, the live
convergence's /api/figures/convergence) carry the same traces, trace names, titles and axis titles with their
units; the page's own summary figures take the exports' style, and its metric names and units are the core's."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from typer.testing import CliRunner

from tests.cli.test_export_figure import service, stored  # noqa: F401 - the stored runs and tuning, the service
from wmrlab.cli.main import app
from wmrlab.core.metric_definitions import METRIC_DEFINITIONS
from wmrlab.reports.figures.style import BOTTOM_LEGEND, axis, base_layout

FRONTEND = Path(__file__).resolve().parents[3] / "frontend" / "js"


def exported(*args: str) -> dict:
    result = CliRunner().invoke(app, ["export", "figure", "--format", "json", *args])
    assert result.exit_code == 0, (result.output, result.exception)
    return json.loads(result.stdout_bytes)


def axis_titles(figure: dict) -> dict[str, str]:
    return {k: v["title"]["text"] for k, v in figure["layout"].items() if re.fullmatch(r"[xy]axis\d*", k)}


def labels(figure: dict) -> tuple:
    """What a reader sees named: the title, the axes' titles (with their units) and the traces' names."""
    return figure["layout"]["title"]["text"], axis_titles(figure), [t.get("name") for t in figure["data"]]


@pytest.mark.parametrize("kind, units", [("path", ["[m]"]), ("errors", ["[m]", "[rad]", "[s]"]),
                                         ("velocities", ["[m/s]", "[rad/s]", "[s]"]),
                                         ("torques", ["[N·m]", "[s]"])])
def test_a_run_figure_is_the_same_from_the_command_line_and_on_the_page(stored, service, kind, units):
    runs = ",".join(map(str, stored.eight_runs))
    export = exported("--db", stored.url, "--runs", runs, "--kind", kind)
    page = service.get("/api/figures", params={"runs": runs, "kinds": kind}).json()["figures"][kind]
    assert page["data"] == export["data"] and len(page["data"]) >= len(stored.eight_runs)
    assert labels(page) == labels(export)
    titles = " ".join(axis_titles(page).values())
    assert all(unit in titles for unit in units), titles


def test_the_convergence_figure_is_the_same_from_the_command_line_on_the_tuning_page_and_live(stored, service):
    export = exported("--db", stored.url, "--tuning", str(stored.tuning_id), "--kind", "convergence")
    page = service.get(f"/api/figures/tunings/{stored.tuning_id}").json()
    assert page["data"] == export["data"] and labels(page) == labels(export)
    assert [t["name"] for t in page["data"]] == ["best", "mean"] and len(page["data"][0]["x"]) >= 1
    # A running tuning's page fills the same figure, served empty, with the generations as they arrive.
    generations = page["layout"]["xaxis"]["range"][1] - 0.5
    live = service.get("/api/figures/convergence", params={"objective": "itae", "generations": int(generations)})
    assert live.status_code == 200
    template = live.json()
    assert labels(template) == labels(page) and template["layout"] == page["layout"]
    for empty, drawn in zip(template["data"], page["data"]):
        assert {k: v for k, v in empty.items() if k not in ("x", "y")} == \
            {k: v for k, v in drawn.items() if k not in ("x", "y")}
    refused = service.get("/api/figures/convergence", params={"objective": "<b>"})
    assert refused.status_code == 422 and "objective" in refused.text


def test_the_page_s_own_figures_take_the_exports_style_and_its_metric_labels_are_the_core_s(service):
    style = service.get("/api/figures/style").json()
    assert style == {"layout": base_layout(), "axis": axis(""), "bottom_legend": BOTTOM_LEGEND}
    served = service.get("/api/metrics").json()["metrics"]
    assert [(m["key"], m["label"], m["unit"]) for m in served] == \
        [(d.key, d.label, d.unit) for d in METRIC_DEFINITIONS.values()]
    assert next(m["unit"] for m in served if m["key"] == "control_energy") == "N²·m²·s"
    # The dashboard keeps no copy of them: no font, colour of a convergence trace or metric unit of its own.
    for script, copies in (("plots.js", ("family:", "#e6e6e6")), ("format.js", ("N²", "unit: \"m\"")),
                           ("views/convergence.js", ("#009E73", "#0072B2", "log scale"))):
        text = (FRONTEND / script).read_text(encoding="utf-8")
        assert not [c for c in copies if c in text], script
