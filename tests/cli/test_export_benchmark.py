"""`wmrlab export benchmark ID|FILE`: a stored benchmark (run by the real job task) and the result file of
`wmrlab benchmark -o FILE` give the same tables; formats by flag or suffix; errors name the field."""

from __future__ import annotations

import csv
import io
import json

import pytest
from tests.cli_runner import cli_runner

from tests.cli.test_export import serving
from tests.reports.latex_compile import compile_latex
from tests.reports.stored import _run_queued
from wmrlab.cli.main import app
from wmrlab.db import Database
from wmrlab.db.migrate import upgrade
from wmrlab.db.repositories import JobStore, RunStore
from wmrlab.db.repositories.benchmarks import BenchmarkStore
from wmrlab.errors import UsageError
from wmrlab.jobs.benchmark_submission import benchmark_payload, benchmark_spec, submit_benchmark
from wmrlab.jobs.submission import Labels

SPEC = {"controllers": ["bsc", "bsc_pid"], "scenarios": ["linear-origin"], "optimizers": ["de", "cmaes", "random"],
        "budget": 20, "population": 10, "seeds": 3}


@pytest.fixture(scope="module")
def results(tmp_path_factory):
    """(database URL, benchmark id, result file) of the same benchmark, once stored and once as a file."""
    directory = tmp_path_factory.mktemp("benchmark-export")
    db = Database(f"sqlite:///{directory / 'wmrlab.sqlite'}")
    upgrade(db)
    spec = benchmark_spec(SPEC, max_work=1e12)
    _, benchmark_id, _ = submit_benchmark(JobStore(db), RunStore(db), BenchmarkStore(db), spec,
                                          benchmark_payload(spec, Labels(name="exported")), max_attempts=1)
    _run_queued(db)
    db.dispose()
    (directory / "spec.json").write_text(json.dumps(SPEC))
    file = directory / "result.json"
    done = cli_runner().invoke(app, ["benchmark", str(directory / "spec.json"), "-o", str(file), "-q",
                                     "--workers", "1"])
    assert done.exit_code == 0, done.output
    return db.url, benchmark_id, file


def export(*args: str) -> str:
    done = cli_runner().invoke(app, ["export", "benchmark", *args])
    assert done.exit_code == 0, (done.output, done.exception)
    return done.stdout


def test_the_leaderboard_of_a_result_file_is_its_summaries_rounded(results):
    _, _, file = results
    report = json.loads(file.read_text())
    rows = list(csv.DictReader(io.StringIO(export(str(file), "--table", "leaderboard", "-f", "csv"))))
    assert len(rows) == len(report["summaries"]) == 2 * 3
    by_cell = {(s["controller"], s["optimizer"]): s for s in report["summaries"]}
    labels = {"bsc": "BSC", "bsc_pid": "BSC+PID"}, {"de": "DE", "cmaes": "CMA-ES", "random": "random"}
    for row in rows:
        (summary,) = [s for (c, o), s in by_cell.items() if (labels[0][c], labels[1][o]) == (row["controller"],
                                                                                             row["optimizer"])]
        assert float(row["median ITAE"]) == round(summary["median"], 4)
        assert float(row["worst"]) == round(summary["worst"], 4) and int(row["seeds"]) == 3


@pytest.mark.parametrize("fmt", ["csv", "md", "latex", "json"])
def test_a_stored_benchmark_gives_the_tables_of_the_same_benchmark_run_by_the_command(results, fmt):
    url, benchmark_id, file = results
    stored = export(str(benchmark_id), "--db", url, "-f", fmt)
    assert stored == export(str(file), "-f", fmt)
    assert "Friedman" in stored or fmt == "csv"


def test_the_format_follows_the_output_suffix_and_the_latex_compiles(results, tmp_path):
    _, _, file = results
    tex = tmp_path / "tables.tex"
    done = cli_runner().invoke(app, ["export", "benchmark", str(file), "-o", str(tex)])
    assert done.exit_code == 0, done.output
    body = tex.read_text()
    assert "\\toprule" in body and "\\caption{Benchmark leaderboard" in body and "Holm" in body
    compile_latex(body, tmp_path)
    markdown = tmp_path / "tables.md"
    assert cli_runner().invoke(app, ["export", "benchmark", str(file), "-o", str(markdown)]).exit_code == 0
    assert markdown.read_text() == export(str(file), "-f", "markdown")


def test_the_server_gives_the_bytes_of_the_database(results):
    url, benchmark_id, _ = results
    with serving(url) as server:
        for fmt in ("csv", "markdown", "latex"):
            args = [str(benchmark_id), "--table", "optimizers", "-f", fmt]
            assert export(*args, "--server", server) == export(*args, "--db", url)


@pytest.mark.parametrize("args, field", [
    (["--table", "medians"], "--table"),
    (["-f", "docx"], "format"),
])
def test_bad_options_name_the_field(results, args, field):
    _, _, file = results
    message = usage_error("export", "benchmark", str(file), *args)
    assert message.startswith(f"{field}: got") and "allowed" in message


def usage_error(*args: str) -> str:
    """The message of the usage error (exit code 2 from `wmrlab`) that the command raises."""
    done = cli_runner().invoke(app, list(args))
    assert isinstance(done.exception, UsageError), (done.output, done.exception)
    return str(done.exception)


def test_what_is_neither_an_id_nor_a_result_file_is_named(results, tmp_path):
    url, _, _ = results
    assert usage_error("export", "benchmark", "latest", "--db", url).startswith("ID|FILE: got 'latest'")
    other = tmp_path / "other.json"
    other.write_text(json.dumps({"spec": {}}))
    assert "lacks summaries, optimizer_tests, controller_tests" in usage_error("export", "benchmark", str(other))
    assert "999" in usage_error("export", "benchmark", "999", "--db", url)
