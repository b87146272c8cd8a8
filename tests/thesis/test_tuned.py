"""The thesis's RMS tables recomputed with tuned gains (small GA runs stand in for the thesis's 30 × 30)."""

from __future__ import annotations

import json

import pytest

from wmrlab.core import simulate
from wmrlab.core.gains import CONTROLLER_LABELS, gains_dict, thesis_gains
from wmrlab.paths import experiments_dir
from wmrlab.reports import render
from wmrlab.scenario import load_document, load_scenario
from wmrlab.thesis.reproduction import RMS_FIELDS, improvement, reproduce
from wmrlab.thesis.tables import tuned_tables
from wmrlab.thesis.tuned import THESIS_RUNS, reproduce_tuned
from tests.reports.latex_compile import compile_latex


@pytest.fixture
def small_runs(tmp_path):
    return _small_runs(tmp_path)


def _small_runs(tmp_path):
    for controller in THESIS_RUNS:
        data = load_document(experiments_dir() / "tuning" / f"{controller}.toml")
        data.update(population=6, generations=2)
        data["scenario"]["duration"] = 1.0
        lines = [f"{k} = {json.dumps(v)}" for k, v in data.items() if not isinstance(v, dict)]
        lines += ["[scenario]", "duration = 1.0", "[scenario.trajectory]", 'type = "linear"']
        (tmp_path / f"{controller}.toml").write_text("\n".join(lines) + "\n")
    return tmp_path


@pytest.fixture(scope="module")
def tuned(tmp_path_factory):
    return reproduce_tuned(tuning_dir=_small_runs(tmp_path_factory.mktemp("runs")))


def test_rows_pair_tuned_gains_with_the_thesis_gains_and_values(small_runs):
    seen = []
    result = reproduce_tuned(on_generation=lambda s, r: seen.append((s.controller, r.generation)), tuning_dir=small_runs)
    assert set(result.results) == set(THESIS_RUNS)
    assert seen == [(c, g) for c in THESIS_RUNS for g in range(3)]
    baseline = reproduce()
    assert len(result.rows) == len(baseline.rows)
    directory = experiments_dir() / "thesis"
    for row, base in zip(result.rows, baseline.rows):
        assert (row.table, row.scenario, row.thesis) == (base.table, base.scenario, base.thesis)
        assert row.thesis_gains == [getattr(base, f) for f in RMS_FIELDS]
        spec = load_scenario(directory / row.scenario)
        gains = result.results[row.controller].best_gains
        tuned = simulate(spec.with_controller(row.controller, gains).to_setup()).metrics
        assert row.tuned == [getattr(tuned, f) for f in RMS_FIELDS]
    for headline in result.headlines:
        pair = [r for r in result.rows if r.table == headline.table]
        npid = next(r for r in pair if r.controller == "bsc_npid")
        other = next(r for r in pair if r.controller != "bsc_npid")
        assert headline.tuned == pytest.approx(improvement(npid.tuned[3], other.tuned[3]))
    assert set(result.as_dict()) == {"tuning", "rows", "headlines"}


def _markdown_rows(text: str, caption: str) -> list[list[str]]:
    """The body rows of the Markdown table whose caption starts with `caption`."""
    block = next(b for b in text.split("Table: ") if b.startswith(caption))
    lines = [ln for ln in block.splitlines() if ln.startswith("|")][2:]
    return [[c.strip() for c in ln.strip("|").split("|")] for ln in lines]


def test_tuned_tables_hold_the_runs_gains_rows_and_headlines_rounded(tuned):
    text = render(tuned_tables(tuned), "markdown")
    objectives = _markdown_rows(text, "GA runs")
    assert [r[0] for r in objectives] == [CONTROLLER_LABELS[c] for c in THESIS_RUNS]
    for cells, controller in zip(objectives, THESIS_RUNS):
        run = tuned.results[controller]
        assert [float(c) for c in cells[2:4]] == [round(run.best_objective, 4),
                                                  round(tuned.thesis_objectives[controller], 4)]
        assert cells[4:] == [str(run.seed), run.stopped_by]
    gains = {r[0]: r[1:] for r in _markdown_rows(text, "Tuned gains")}
    for i, controller in enumerate(THESIS_RUNS):
        for name, value in tuned.results[controller].best_gains.items():
            assert float(gains[name][2 * i]) == round(value, 4)
            assert float(gains[name][2 * i + 1]) == round(gains_dict(thesis_gains(controller))[name], 4)
    rows = _markdown_rows(text, "RMS errors of Tables 5.3–5.15 with the tuned gains")
    assert len(rows) == len(tuned.rows) == 18
    for cells, row in zip(rows, tuned.rows):
        assert cells[:2] == [row.table, row.label]
        assert [float(c) for c in cells[4:]] == [round(v, 4) for v in (*row.tuned, row.thesis_gains[3],
                                                                           row.thesis[3])]
    headlines = _markdown_rows(text, "Headline reductions")
    assert [[h[0]] + [float(c.rstrip(" %")) for c in h[2:]] for h in headlines] == [
        [h.table, round(h.tuned, 2), round(h.thesis_gains, 2), round(h.thesis, 2)] for h in tuned.headlines]


def test_tuned_tables_compile_as_latex(tuned, tmp_path):
    latex = render(tuned_tables(tuned), "latex")
    assert latex.count(r"\begin{table}") == 4 and r"\label{tab:reproduction-tuned}" in latex
    compile_latex(latex, tmp_path)
