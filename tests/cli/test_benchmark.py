"""`wmrlab benchmark SPEC` through the command line: tables, --json, --out and errors naming the field."""

from __future__ import annotations

import json

from tests.cli_runner import cli_runner

from wmrlab.cli.main import app

SPEC = """
controllers = ["bsc"]
scenarios = ["linear-origin"]
optimizers = ["de", "random"]
budget = 12
population = 6
seeds = 2
"""


def test_tables_json_and_out_file(tmp_path):
    path = tmp_path / "bench.toml"
    path.write_text(SPEC)
    out = tmp_path / "result.json"
    result = cli_runner().invoke(app, ["benchmark", str(path), "--json", "--out", str(out), "-q"])
    assert result.exit_code == 0, result.output
    report = json.loads(result.output)
    assert report["complete"] and report["cells_done"] == 4 and report["simulations"] == 48
    assert json.loads(out.read_text())["cells"] == report["cells"]
    text = cli_runner().invoke(app, ["benchmark", str(path), "--table", "leaderboard", "--format", "csv", "-q"])
    assert text.exit_code == 0 and text.output.splitlines()[0].startswith("scenario,controller,optimizer")


def test_a_bad_spec_names_the_field(tmp_path):
    path = tmp_path / "bench.toml"
    path.write_text('optimizers = ["pso"]\n')
    result = cli_runner().invoke(app, ["benchmark", str(path)])
    assert result.exit_code != 0
    assert "optimizers.0" in str(result.exception) or "optimizers.0" in result.output


def test_cells_tuned_on_two_processes_are_those_tuned_here(tmp_path):
    path = tmp_path / "bench.toml"
    path.write_text(SPEC.replace('optimizers = ["de", "random"]', 'optimizers = ["de", "tpe", "random"]'))
    reports = []
    for workers in ("1", "2"):
        result = cli_runner().invoke(app, ["benchmark", str(path), "--json", "-q", "--workers", workers])
        assert result.exit_code == 0, result.output
        reports.append(json.loads(result.output))
    here, pool = ([{**c, "elapsed": 0} for c in r["cells"]] for r in reports)
    assert pool == here and len(here) == 6  # same cells, in the spec's order, whichever process tuned them
    assert reports[1]["summaries"] == reports[0]["summaries"]


def test_workers_below_one_are_refused():
    result = cli_runner().invoke(app, ["benchmark", "preset:benchmarks/quick", "--workers", "0"])
    assert result.exit_code != 0 and str(result.exception).startswith("--workers: got 0")
