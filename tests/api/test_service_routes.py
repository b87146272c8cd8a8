from __future__ import annotations

from wmrlab.paths import experiments_dir
from wmrlab.scenario import ScenarioSpec, load_document


def test_health_names_the_schema_and_the_executor(client):
    health = client.get("/api/health").json()
    assert health["status"] == "ok" and health["schema_revision"]
    assert "process pool of 1" in health["executor"] and isinstance(health["jobs"], dict)
    assert set(health["plugins"]) == {"loaded", "refused"}  # contents: tests/core/test_plugin_package.py


def test_presets_list_the_experiment_files_ready_to_submit(client):
    presets = client.get("/api/presets").json()
    paths = {p["path"]: p for p in presets}
    thesis = sorted(p.relative_to(experiments_dir()).as_posix()
                    for p in (experiments_dir() / "thesis").glob("*.toml") if p.name != "tables.toml")
    assert set(thesis) <= set(paths)
    assert any(p["kind"] == "tuning" for p in presets)
    eight = paths["thesis/eight-origin-bsc.toml"]
    assert eight["kind"] == "scenario" and eight["document"] == load_document(
        experiments_dir() / "thesis" / "eight-origin-bsc.toml")
    assert ScenarioSpec.parse(eight["normalised"]).content_hash() == ScenarioSpec.parse(eight["document"]).content_hash()


def test_thesis_reproduction_pairs_every_table_row_with_the_printed_values(client):
    thesis = client.get("/api/thesis").json()
    tables = load_document(experiments_dir() / "thesis" / "tables.toml")
    assert len(thesis["rows"]) == len(tables["row"])
    assert [r["thesis"] for r in thesis["rows"]] == [r["thesis"] for r in tables["row"]]
    assert len(thesis["headlines"]) == len(tables.get("headline", []))


def test_every_view_url_serves_the_dashboard_and_plotly_comes_from_the_package(client):
    for url in ("/", "/runs", "/new", "/compare?runs=1,2", "/thesis", "/jobs", "/jobs/7", "/tunings", "/tunings/3",
                "/campaigns/2"):
        response = client.get(url)
        assert response.status_code == 200 and response.headers["content-type"].startswith("text/html"), url
    plotly = client.get("/static/vendor/plotly.min.js")
    assert plotly.status_code == 200 and "javascript" in plotly.headers["content-type"]
    assert len(plotly.content) > 1_000_000
    assert client.get("/api/nothing-here").status_code == 404


def test_openapi_documents_the_endpoints(client):
    paths = client.get("/openapi.json").json()["paths"]
    for path in ("/api/jobs", "/api/jobs/{job_id}/events", "/api/runs/{run_id}/timeseries", "/api/compare",
                 "/api/presets", "/api/health", "/api/tunings/{tuning_id}"):
        assert path in paths
    assert client.get("/docs").status_code == 200
