"""`wmrlab export` on a database filled by the real job tasks, and through a running service over HTTP."""

from __future__ import annotations

import csv
import io
import json
from contextlib import contextmanager

import numpy as np
import pytest
from scipy.io import loadmat
from tests.cli_process import run, run_each
from tests.cli_runner import cli_runner

from tests.api.live import serve_in_thread
from tests.reports.latex_compile import compile_latex
from tests.reports.stored import populate
from wmrlab.cli.main import app
from wmrlab.db import Database
from wmrlab.db.repositories import RunStore, TuningStore

RMS = ("rms_ex", "rms_ey", "rms_eth", "rms_epose")


@pytest.fixture(scope="module")
def stored(tmp_path_factory):
    return populate(tmp_path_factory.mktemp("export") / "wmrlab.sqlite")


@pytest.fixture(scope="module")
def db(stored):
    database = Database(stored.url)
    yield database
    database.dispose()


def export(*args: str) -> bytes:
    result = cli_runner().invoke(app, ["export", *args])
    assert result.exit_code == 0, (result.output, result.exception)
    return result.stdout_bytes


def table_rows(text: str) -> list[dict]:
    return list(csv.DictReader(io.StringIO(text)))


def test_tables_of_a_job_keep_its_order_and_equal_the_stored_metrics_rounded(stored, db):
    rows = table_rows(export("tables", "--db", stored.url, "--job", str(stored.linear_job), "-f", "csv").decode())
    runs = RunStore(db).get_many(stored.linear_runs)
    assert [r["Run"] for r in rows] == ["BSC+NPID", "BSC", "reduced by % (BSC+NPID over BSC)"]
    for row, run in zip(rows, runs):
        assert [float(row[h]) for h in ("e_x (m)", "e_y (m)", "e_θ (rad)", "e_pose (m)")] == \
            [round(run.metrics[m], 4) for m in RMS]
    npid, bsc = runs
    expected = 100 * (bsc.metrics["rms_epose"] - npid.metrics["rms_epose"]) / bsc.metrics["rms_epose"]
    assert float(rows[2]["e_pose (m)"]) == round(expected, 2)


def test_runs_are_rows_in_the_order_given_with_the_metrics_asked(stored, db):
    ids = stored.eight_runs[::-1]
    text = export("tables", "--db", stored.url, "--runs", ",".join(map(str, ids)), "--metrics",
                  "itae,settling_time,peak_torque,control_energy", "--precision", "6", "-f", "json").decode()
    table, = json.loads(text)["tables"]
    data = [r for r in table["rows"] if r["kind"] == "data"]
    assert [r["run_id"] for r in data] == ids
    runs = RunStore(db).get_many(ids)
    for row, run in zip(data, runs):
        for key in ("itae", "settling_time", "peak_torque", "control_energy"):
            assert row["cells"][key] == round(run.metrics[key], 6)
    best = min(runs, key=lambda r: r.metrics["itae"]).id
    assert [r["run_id"] for r in data if "itae" in r["best"]] == [best]


def test_tag_scenario_and_group_by_select_and_split(stored, db):
    tagged = export("tables", "--db", stored.url, "--tag", "paper", "-f", "csv").decode()
    assert [r["Run"] for r in table_rows(tagged)][:2] == ["BSC+NPID", "BSC"]
    prefix = RunStore(db).get(stored.eight_runs[0]).scenario_hash[:8]
    by_scenario = json.loads(export("tables", "--db", stored.url, "--scenario", prefix, "-f", "json"))
    assert [r["run_id"] for r in by_scenario["tables"][0]["rows"] if r["kind"] == "data"] == stored.eight_runs
    everything = ",".join(map(str, stored.linear_runs + stored.eight_runs + stored.tuned_runs))
    grouped = json.loads(export("tables", "--db", stored.url, "--runs", everything, "--group-by", "scenario",
                                "-f", "json"))["tables"]
    assert [[r["run_id"] for r in t["rows"] if r["kind"] == "data"] for t in grouped] == \
        [stored.linear_runs, stored.eight_runs, stored.tuned_runs]


def test_latex_written_to_a_file_compiles(stored, tmp_path):
    out = tmp_path / "compare.tex"
    export("tables", "--db", stored.url, "--job", str(stored.eight_job), "-m", "rms,itae", "-o", str(out))
    text = out.read_text()
    assert text.startswith(r"\begin{table}") and r"\label{tab:compare-" in text and r"\textbf{" in text
    compile_latex(text, tmp_path)


def test_gains_of_a_tuning_job_and_of_runs(stored, db):
    tuning = TuningStore(db).get(stored.tuning_id)
    rows = table_rows(export("gains", "--db", stored.url, "--job", str(stored.tune_job), "-f", "csv").decode())
    assert len(rows) == 1 and rows[0]["Gains"] == f"tuning {tuning.id}"
    assert [float(rows[0][t]) for t in ("Kx", "Ky", "Kθ", "k1", "k2")] == \
        [round(tuning.best_gains[g], 4) for g in ("kx", "ky", "kth", "k1", "k2")]
    assert float(rows[0]["ITAE"]) == round(tuning.best_objective, 4)
    tables = json.loads(export("gains", "--db", stored.url, "--runs", ",".join(map(str, stored.eight_runs)),
                               "-f", "json"))["tables"]
    assert [t["key"] for t in tables] == ["gains-bsc-npid", "gains-bsc-pid", "gains-bsc"]
    assert tables[0]["columns"][1]["group"] == "NPID 1"


def test_history_has_one_row_per_stored_generation(stored, db):
    tuning = TuningStore(db).get(stored.tuning_id)
    rows = table_rows(export("history", "--db", stored.url, "--job", str(stored.tune_job)).decode())
    assert [int(r["generation"]) for r in rows] == [g.generation for g in tuning.history]
    assert [float(r["best ITAE"]) for r in rows] == [round(g.best, 4) for g in tuning.history]
    assert [float(r["Kx"]) for r in rows] == [round(g.best_gains["kx"], 4) for g in tuning.history]


def test_timeseries_csv_is_the_stored_series_and_the_mat_loads_with_column_vectors(stored, db, tmp_path):
    run_id = stored.linear_runs[0]
    channels, values = RunStore(db).series(run_id)
    rows = list(csv.reader(io.StringIO(export("timeseries", str(run_id), "--db", stored.url).decode())))
    assert rows[0] == channels and np.array_equal(np.array(rows[1:], dtype=float), values)
    out = tmp_path / "run.mat"
    export("timeseries", str(run_id), "--db", stored.url, "-o", str(out))
    mat = loadmat(out)
    assert all(mat[c].shape == (values.shape[0], 1) for c in channels + ["e_pose", "tau_d"])
    assert np.array_equal(mat["theta"][:, 0], values[:, channels.index("theta")])
    assert mat["run"]["controller"][0, 0][0] == "bsc_npid"


def test_bad_selections_are_one_line_errors_with_a_non_zero_exit(stored, tmp_path):
    missing = tmp_path / "none.sqlite"
    cases = [
        (["tables", "--db", stored.url, "--runs", f"{stored.linear_runs[0]},999"], "error: no run with id 999"),
        (["tables", "--db", stored.url, "--tag", "no-such-tag"], "no stored run matches"),
        (["tables", "--db", stored.url], "error: selection: name runs by id (--runs), --job, --tag or --scenario"),
        (["tables", "--db", stored.url, "--runs", "1,x"], "error: runs: got '1,x'; allowed: positive run ids"),
        (["tables", "--db", stored.url, "--runs", "1", "-m", "itae,bogus"], "error: metrics: got 'bogus'"),
        (["tables", "--db", stored.url, "--runs", "1", "-f", "docx"], "error: format: got 'docx'; allowed: csv"),
        (["tables", "--db", stored.url, "--scenario", "ffffff"], "error: scenario: got 'ffffff'; no stored scenario"),
        (["timeseries", "1", "--db", stored.url, "-f", "latex"], "error: format: got 'latex'; a time series"),
        (["history", "--db", stored.url, "--job", str(stored.linear_job)], "error: no tuning of job with id"),
        (["tables", "--db", stored.url, "--server", "http://127.0.0.1:9", "--runs", "1"], "not both"),
    ]
    *answers, done = run_each(*(["export", *args] for args, _ in cases),
                              ["export", "tables", "--db", f"sqlite:///{missing}", "--runs", "1"])
    for (args, message), answer in zip(cases, answers, strict=True):
        assert answer.returncode == 2, (args, answer)
        assert answer.stdout == "" and answer.stderr.count("\n") == 1 and message in answer.stderr, (args, answer)
    # A database that is not there is a failure (1), not a usage error, and an export never creates one.
    assert done.returncode == 1 and done.stdout == ""
    assert done.stderr == (f"error: no database at sqlite:///{missing}; "
                           f"`wmrlab db upgrade --db sqlite:///{missing}` creates it\n")
    assert not missing.exists() and not missing.parent.joinpath("none.sqlite-wal").exists()


@contextmanager
def serving(url: str, **settings):
    """The service on a free loopback port, in a thread, without a dispatcher (nothing to run)."""
    from wmrlab.api import create_app
    from wmrlab.settings import Settings

    with serve_in_thread(create_app(Settings(database_url=url, workers=0, **settings))) as address:
        yield address


@pytest.fixture(scope="module")
def server(stored):
    with serving(stored.url) as url:
        yield url


def test_a_server_that_requires_tokens_is_asked_with_token_or_wmrlab_token(stored, db, monkeypatch):
    from wmrlab.db.repositories.tokens import TokenStore

    _, secret = TokenStore(db).create("exporter", "read")
    ids = ",".join(map(str, stored.eight_runs))
    args = ["tables", "--runs", ids, "-m", "rms,itae", "-f", "csv"]
    with serving(stored.url, auth="required") as url:
        refused = run("export", *args, "--server", url)
        assert refused.returncode == 2 and "API token is required" in refused.stderr
        assert export(*args, "--server", url, "--token", secret) == export(*args, "--db", stored.url)
        monkeypatch.setenv("WMRLAB_TOKEN", secret)
        assert export(*args, "--server", url) == export(*args, "--db", stored.url)


def test_the_server_gives_the_same_bytes_as_the_database(stored, server, tmp_path):
    ids = ",".join(map(str, stored.eight_runs))
    for fmt in ("csv", "markdown", "latex", "json"):
        args = ["tables", "--runs", ids, "-m", "rms,itae", "-f", fmt]
        assert export(*args, "--server", server) == export(*args, "--db", stored.url)
    assert export("gains", "--job", str(stored.tune_job), "--server", server) == \
        export("gains", "--job", str(stored.tune_job), "--db", stored.url)
    assert export("history", "--tuning", str(stored.tuning_id), "--server", server) == \
        export("history", "--tuning", str(stored.tuning_id), "--db", stored.url)
    out = tmp_path / "remote.mat"
    export("timeseries", str(stored.linear_runs[1]), "--server", server, "-o", str(out))
    assert out.read_bytes() == cli_runner().invoke(
        app, ["export", "timeseries", str(stored.linear_runs[1]), "--db", stored.url, "-f", "mat"]).stdout_bytes


def test_server_errors_come_back_as_the_error_line(server):
    done, unreachable = run_each(["export", "tables", "--server", server, "--runs", "999"],
                                 ["export", "tables", "--server", "http://127.0.0.1:9", "--runs", "1"])
    # The service refused the request (404): a usage error; no service there: a failure.
    assert done.returncode == 2 and "error: server http://127.0.0.1" in done.stderr and "no run with id 999" in done.stderr
    assert unreachable.returncode == 1 and unreachable.stderr.startswith("error: server http://127.0.0.1:9")
