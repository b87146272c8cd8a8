"""/api/thesis/realistic: Tables 5.10–5.15 on the machine, computed in a background process, with downloads."""

from __future__ import annotations

import csv
import io
import time

import pytest

from wmrlab.core import simulate
from wmrlab.paths import experiments_dir
from wmrlab.scenario import load_scenario
from wmrlab.thesis.realistic import COMPARISON_TABLES, STATED_RATES, on_the_machine

RATE = 100.0


def _ready(client, rate: float, timeout: float = 600.0) -> dict:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        response = client.get("/api/thesis/realistic", params={"rate": rate})
        assert response.status_code in (200, 202), response.text
        body = response.json()
        if response.status_code == 200:
            assert body["status"] == "ready"
            return body
        assert body["status"] == "computing" and body["rate"] == rate and body["rows"] == []
        time.sleep(1.0)
    raise AssertionError(f"not computed within {timeout} s")


@pytest.fixture(scope="module")
def realistic(client):
    """The 100-Hz comparison; the download asked for first finds it still computing (409)."""
    early = client.get("/api/thesis/realistic/tables", params={"rate": RATE, "format": "csv"})
    assert early.status_code == 409, early.text
    assert "still being computed" in early.json()["detail"][0]["message"]
    return _ready(client, RATE)


def test_an_unoffered_rate_is_refused_naming_the_field_and_the_rates(client):
    response = client.get("/api/thesis/realistic", params={"rate": 30})
    assert response.status_code == 422
    (error,) = response.json()["detail"]
    assert error["field"] == "rate" and error["value"] == 30
    assert all(f"{r:g}" in error["message"] for r in STATED_RATES)
    assert client.get("/api/thesis/realistic/tables", params={"rate": 30}).status_code == 422


def test_every_comparison_run_with_both_gain_sets_as_simulated_directly(realistic):
    rows = realistic["rows"]
    assert {r["table"] for r in rows} == set(COMPARISON_TABLES)
    assert len([r for r in rows if r["gains"] == "thesis"]) == len([r for r in rows if r["gains"] == "tuned"]) == 12
    assert set(realistic["tuned_gains"]) == {r["controller"] for r in rows}
    row = next(r for r in rows if r["table"] == "5.14" and r["controller"] == "bsc_pid" and r["gains"] == "tuned")
    spec = load_scenario(experiments_dir() / "thesis" / row["scenario"])
    direct = simulate(on_the_machine(spec, RATE, realistic["tuned_gains"]["bsc_pid"]).to_setup()).metrics
    assert row["rms_epose"] == direct.rms_epose and row["electrical_energy"] == direct.electrical_energy
    assert row["peak_current"] == direct.peak_current and row["diverged"] == direct.diverged
    for r in rows:  # the drive's current limit bounds every run's current
        assert r["peak_current"] <= 4.0 + 1e-9
        assert r["tracks"] == (not r["diverged"] and not r["lost_tracking"])


def test_rankings_and_holds_follow_from_the_rows(realistic):
    for table in COMPARISON_TABLES:
        for gains in ("thesis", "tuned"):
            tracking = [r for r in realistic["rows"] if r["table"] == table and r["gains"] == gains and r["tracks"]]
            ranking = [r["label"] for r in sorted(tracking, key=lambda r: r["rms_epose"])]
            assert realistic["rankings"][table][gains] == ranking
            assert realistic["holds"][table][gains] == (ranking == realistic["printed_rankings"][table])


def test_the_tables_download_in_each_format(client, realistic):
    response = client.get("/api/thesis/realistic/tables", params={"rate": RATE, "format": "csv", "precision": 6})
    assert response.status_code == 200
    assert response.headers["content-type"] == "text/csv; charset=utf-8"
    assert response.headers["content-disposition"] == 'attachment; filename="wmrlab-thesis-realistic-100hz.csv"'
    lines = [line for line in response.text.splitlines() if line.startswith(("controller,", "BSC"))]
    header = next(csv.reader([lines[0]]))
    first = dict(zip(header, next(csv.reader([lines[1]]))))  # Table 5.10, BSC+NPID with the thesis's gains
    row = realistic["rows"][0]
    assert (row["table"], row["gains"]) == ("5.10", "thesis")
    assert float(first["peak current (A)"]) == pytest.approx(row["peak_current"], abs=1e-6)
    assert float(first["electrical energy (J)"]) == pytest.approx(row["electrical_energy"], abs=1e-6)
    latex = client.get("/api/thesis/realistic/tables", params={"rate": RATE, "format": "latex"})
    assert latex.status_code == 200 and latex.headers["content-type"].startswith("application/x-latex")
    assert r"\label{tab:realistic-5-10}" in latex.text and r"$I_\mathrm{max}$ active" in latex.text
    markdown = client.get("/api/thesis/realistic/tables", params={"rate": RATE, "format": "markdown"}).text
    assert "Table 5.15 on the machine" in markdown and "| tuned gains |" in markdown


def test_the_dashboard_serves_the_page(client):
    response = client.get("/thesis/realistic")
    assert response.status_code == 200 and "text/html" in response.headers["content-type"]
    assert 'href="/thesis/realistic"' in response.text  # in the navigation
