"""A figure exported from the command line (`wmrlab export figure --format json`) and the same figure as the
dashboard draws it (the API routes its pages call: /api/figures, /api/figures/tunings/{id}[/pareto], the live
convergence's /api/figures/convergence, /api/figures/campaigns/{id}, the benchmark's fronts'
/api/figures/pareto) carry the same traces, trace names, titles and axis titles with their units; the page
keeps no figure definition of its own, and its metric names and units are the core's."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
from typer.testing import CliRunner

from fastapi.testclient import TestClient

from tests.api.conftest import api_settings
from tests.cli.test_export_figure import service, stored  # noqa: F401 - the stored runs and tuning, the service
from tests.reports.figures.stored_studies import populate_studies
from wmrlab.api import create_app
from wmrlab.cli.main import app
from wmrlab.core.metric_definitions import METRIC_DEFINITIONS
from wmrlab.reports.figures.style import BOTTOM_LEGEND, axis, base_layout

FRONTEND = Path(__file__).resolve().parents[3] / "frontend" / "js"
# The views that draw served figures, and what a figure defined in the page would show: a layout, an axis,
# a hover text, a fill colour or a metric's unit of its own.
SERVED_VIEWS = ("campaign", "campaign_figures", "campaign_scatter", "pareto_figure")
DEFINITIONS = ("baseLayout", "axis(", "hovertemplate", "rgba(", "METRIC_BY_KEY")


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
                           ("views/convergence.js", ("#009E73", "#0072B2", "log scale")),
                           *((f"views/{name}.js", DEFINITIONS) for name in SERVED_VIEWS)):
        text = (FRONTEND / script).read_text(encoding="utf-8")
        assert not [c for c in copies if c in text], script


# The campaign and Pareto figures: a sweep (with random draws and a band), a 2-D grid, an NSGA-II tuning.
@pytest.fixture(scope="module")
def studies(tmp_path_factory):
    return populate_studies(tmp_path_factory.mktemp("studies") / "wmrlab.sqlite")


@pytest.fixture(scope="module")
def studies_page(studies):
    with TestClient(create_app(api_settings(studies.url), dispatch=False)) as client:
        yield client


@pytest.mark.parametrize("campaign, kind, units, look", [
    ("sweep", "sweep", ["[m]", "[N·m]"], []), ("sweep", "sweep", ["/ value at 0", "[N·m]"], ["--relative"]),
    ("sweep", "box", ["[m]"], []), ("sweep", "scatter", ["[m]", "[kg]"], []),
    ("grid", "heatmap", ["[N·m]", "[rad/s]"], ["--statistic", "p95", "--shared-scale"])])
def test_a_campaign_figure_is_the_same_from_the_command_line_and_on_the_page(studies, studies_page, campaign,
                                                                             kind, units, look):
    campaign_id = getattr(studies, campaign)
    export = exported("--db", studies.url, "--campaign", str(campaign_id), "--kind", kind, *look)
    params = {"relative": "--relative" in look, "shared": "--shared-scale" in look}
    if "--statistic" in look:
        params["statistic"] = "p95"
    page = studies_page.get(f"/api/figures/campaigns/{campaign_id}", params=params).json()["figures"][kind]
    assert page["data"] == export["data"] and labels(page) == labels(export)
    titles = " ".join(axis_titles(page).values())
    assert all(unit in titles for unit in units), titles


def test_the_campaign_figures_draw_the_stored_summary_and_samples(studies, studies_page):
    stored = studies_page.get(f"/api/campaigns/{studies.sweep}", params={"samples": "false"}).json()
    summary, labels_ = stored["summary"], stored["labels"]
    served = studies_page.get(f"/api/figures/campaigns/{studies.sweep}").json()
    assert list(served["figures"]) == ["sweep", "box", "scatter"]
    assert served["rows"] == summary["samples"] == 9
    figures = served["figures"]
    lines = [t for t in figures["sweep"]["data"] if t.get("mode") == "lines+markers"]
    assert [t["name"] for t in lines] == labels_
    for line, points in zip(lines, summary["points"]):  # the band's statistic along the swept amplitude
        assert line["x"] == [0.0, 6.0, 12.0] and line["y"] == points[summary["band"]["statistic"]]
    boxes = [t for t in figures["box"]["data"] if t["type"] == "box"]
    for box, entry in zip(boxes, summary["controllers"]):
        stats = entry["statistics"]["rms_epose"]
        assert (box["q1"], box["median"], box["upperfence"]) == \
            ([stats["p25"]], [stats["p50"]], [stats["p95"]])
    samples = studies_page.get(f"/api/campaigns/{studies.sweep}/samples").json()["items"]
    points = [t for t in figures["scatter"]["data"] if t["meta"]["slot"] == 1]
    converged = [s for s in samples if not s["metrics"][1]["diverged"]]
    assert points[0]["x"] == [s["parameters"]["plant.mass"] for s in converged]
    assert points[0]["y"] == [s["metrics"][1]["rms_epose"] for s in converged]
    other = studies_page.get(f"/api/figures/campaigns/{studies.sweep}",
                             params={"metric": "itae", "kinds": "box"})
    assert labels(other.json()["figures"]["box"])[1]["yaxis"] == "ITAE"
    grid = studies_page.get(f"/api/figures/campaigns/{studies.grid}").json()["figures"]
    stats = studies_page.get(f"/api/campaigns/{studies.grid}", params={"samples": "false"}).json()["summary"]
    mean = stats["points"][2]["mean"]
    assert list(grid) == ["heatmap"] and grid["heatmap"]["data"][2]["z"] == [mean[0:3], mean[3:6]]
    for params, field in (({"kinds": "heatmap"}, "kind"), ({"statistic": "p1"}, "statistic"),
                          ({"metric": "speed"}, "metric")):
        refused = studies_page.get(f"/api/figures/campaigns/{studies.sweep}", params=params)
        assert refused.status_code == 422 and refused.json()["detail"][0]["field"] == field, refused.text
    assert studies_page.get("/api/figures/campaigns/99").status_code == 404


def test_the_pareto_figure_is_the_same_from_the_command_line_on_the_tuning_page_and_filled_by_a_page(
        studies, studies_page):
    export = exported("--db", studies.url, "--tuning", str(studies.pareto_tuning), "--kind", "pareto")
    page = studies_page.get(f"/api/figures/tunings/{studies.pareto_tuning}/pareto").json()
    assert page["data"] == export["data"] and labels(page) == labels(export)
    assert labels(page) == ("ITAE against peak torque", {"xaxis": "ITAE", "yaxis": "peak |τ| [N·m]"}, ["BSC"])
    front = studies_page.get(f"/api/tunings/{studies.pareto_tuning}").json()["result"]["front"]
    assert page["data"][0]["x"] == [p["itae"] for p in front] and page["data"][0]["y"] == [p["peak_torque"]
                                                                                          for p in front]
    # A page holding fronts of its own (a benchmark's) fills the same figure, served with one empty front.
    template = studies_page.get("/api/figures/pareto",
                                params={"objective": "itae", "against": "peak_torque"}).json()
    assert template["layout"] == page["layout"]
    own = ("x", "y", "text", "name", "line")
    assert {k: v for k, v in template["data"][0].items() if k not in own} == \
        {k: v for k, v in page["data"][0].items() if k not in own}


def test_a_tuning_without_a_front_and_a_front_without_a_tuning_are_refused_by_name(stored, service,
                                                                                   studies_page):
    refused = service.get(f"/api/figures/tunings/{stored.tuning_id}/pareto")  # a GA tuning
    assert refused.status_code == 422 and refused.json()["detail"][0]["field"] == "kind"
    result = CliRunner().invoke(app, ["export", "figure", "--db", stored.url, "--runs", "1", "--kind",
                                      "pareto"])
    assert result.exit_code != 0 and "a tuning's" in str(result.exception or result.output)
    assert studies_page.get("/api/figures/pareto", params={"against": "<b>"}).status_code == 422
