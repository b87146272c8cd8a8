"""The realism metrics in comparison-table exports: columns when a compared run has the layers, none otherwise."""

from __future__ import annotations

import csv
import io

import pytest
from fastapi.testclient import TestClient

from wmrlab.api import create_app
from wmrlab.core import simulate
from wmrlab.db import Database
from wmrlab.db.job_states import JobKind
from wmrlab.db.migrate import upgrade
from wmrlab.db.repositories import JobStore, RunStore
from wmrlab.errors import SpecError
from wmrlab.jobs.execution import Invocation, execute
from wmrlab.jobs.submission import Labels, simulate_payload, simulation_specs, submit
from wmrlab.reports import ComparedRun, comparison_table, render
from wmrlab.reports.columns import REALISM_METRICS, resolve_metrics
from wmrlab.reports.exports import export_tables
from wmrlab.db.selection import select_records
from wmrlab.records.selection import RunSelection
from wmrlab.settings import Settings
from wmrlab.scenario import ScenarioSpec

MACHINE = {"duration": 1.0, "trajectory": {"type": "linear", "vx": 0.3, "vy": 0.4}, "robot": "thesis",
           "control": {"rate": 100.0}, "actuator": {"type": "dc_motor"}}
PLAIN = {"duration": 1.0, "trajectory": {"type": "linear", "vx": 0.3, "vy": 0.4}}
HEADINGS = ("peak current (A)", "peak voltage (V)", "electrical energy (J)", "τ_max active (fraction)",
            "I_max active (fraction)", "V_max active (fraction)")


def _selected(db, selection):
    return [ComparedRun.of(r) for r in select_records(db, selection)], selection


def _summary(run_id: int, metrics: dict) -> ComparedRun:
    return ComparedRun(id=run_id, controller="bsc_npid", metrics=metrics)


def test_a_machine_run_adds_the_realism_columns_and_a_thesis_comparison_has_none():
    thesis = _summary(1, {"rms_epose": 0.1})
    machine = _summary(2, {"rms_epose": 0.2, **{k: 0.5 for k in REALISM_METRICS}})
    plain = comparison_table([thesis, _summary(3, {"rms_epose": 0.3})], "e_pose")
    assert [c.key for c in plain.columns] == ["run", "rms_epose"]
    mixed = comparison_table([thesis, machine], "e_pose")
    assert [c.key for c in mixed.columns] == ["run", "rms_epose", *REALISM_METRICS]
    assert mixed.rows[0].cells[2:] == (None,) * len(REALISM_METRICS)  # the thesis run has no motors
    assert mixed.rows[1].cells[2:] == (0.5,) * len(REALISM_METRICS)
    reduction = mixed.rows[2]
    assert reduction.kind == "reduction" and reduction.cells[2:] == (None,) * len(REALISM_METRICS)
    assert any("∫ (u_R i_R + u_L i_L) dt" in note for note in mixed.notes)


def test_naming_realism_metrics_keeps_the_choice():
    machine = _summary(2, {"rms_epose": 0.2, **{k: 0.5 for k in REALISM_METRICS}})
    table = comparison_table([machine], "e_pose,peak_current")
    assert [c.key for c in table.columns] == ["run", "rms_epose", "peak_current"]
    assert resolve_metrics("realism") == REALISM_METRICS
    assert resolve_metrics("current,electrical") == ("peak_current", "electrical_energy")
    with pytest.raises(SpecError, match="realism"):
        resolve_metrics("amps")


@pytest.fixture(scope="module")
def stored(tmp_path_factory):
    """A database with a run on the machine and the same run without the layers, through the jobs path."""
    db = Database(f"sqlite:///{tmp_path_factory.mktemp('realism-exports') / 'wmrlab.sqlite'}")
    upgrade(db)
    jobs, runs = JobStore(db), RunStore(db)
    ids = []
    for scenario in (MACHINE, PLAIN):
        payload = simulate_payload(simulation_specs(scenario, ["bsc_npid"]), Labels())
        job, _ = submit(jobs, runs, JobKind.SIMULATE, payload, max_attempts=1)
        ids.append(job.id)
    for claimed in jobs.claim("tests", limit=10, lease_seconds=600):
        assert execute(Invocation(task=claimed.job.kind, lease=claimed.lease, payload=claimed.job.payload,
                                  database_url=db.url)) == "succeeded"
    machine, plain = (jobs.get(i).run_ids[0] for i in ids)
    yield db, machine, plain
    db.dispose()


def test_stored_machine_runs_export_their_costs_as_simulated(stored):
    db, machine, plain = stored
    text = export_tables(*_selected(db, RunSelection(runs=(machine, plain))), fmt="csv", precision=6).text
    rows = list(csv.DictReader(io.StringIO(text)))
    direct = simulate(ScenarioSpec.parse({**MACHINE, "controller": "bsc_npid"}).to_setup()).metrics
    assert float(rows[0]["peak current (A)"]) == pytest.approx(direct.peak_current, abs=1e-6)
    assert float(rows[0]["electrical energy (J)"]) == pytest.approx(direct.electrical_energy, abs=1e-6)
    assert float(rows[0]["I_max active (fraction)"]) == pytest.approx(direct.current_limit_time, abs=1e-6)
    assert rows[1]["peak current (A)"] == ""  # the run without motors
    thesis_only = export_tables(*_selected(db, RunSelection(runs=(plain,))), fmt="markdown").text
    assert not any(h in thesis_only for h in HEADINGS)
    latex = export_tables(*_selected(db, RunSelection(runs=(machine, plain))), fmt="latex").text
    assert r"$I_\mathrm{max}$ active" in latex


def test_rest_exports_carry_the_same_columns(stored):
    db, machine, plain = stored
    settings = Settings(database_url=db.url, workers=0, allowed_hosts="testserver")
    with TestClient(create_app(settings)) as client:
        both = client.get("/api/export/tables", params={"runs": f"{machine},{plain}", "format": "csv"})
        compare = client.get("/api/compare", params={"runs": f"{machine},{plain}", "format": "csv"})
        alone = client.get("/api/export/tables", params={"runs": str(plain), "format": "csv"})
    assert both.status_code == 200 and both.content == compare.content
    assert all(h in both.text.splitlines()[0] for h in HEADINGS)
    assert not any(h in alone.text for h in HEADINGS)
    expected = render([comparison_table([ComparedRun(id=plain, controller="bsc_npid", metrics={})])], "csv")
    assert alone.text.splitlines()[0] == expected.splitlines()[0]
