"""The thesis's RMS tables recomputed with tuned gains (small GA runs stand in for the thesis's 30 × 30)."""

from __future__ import annotations

import json

import pytest

from wmrlab.core import simulate
from wmrlab.paths import experiments_dir
from wmrlab.reproduction import RMS_FIELDS, improvement, reproduce
from wmrlab.spec import load_document, load_scenario
from wmrlab.tuning.thesis import THESIS_RUNS, reproduce_tuned


@pytest.fixture
def small_runs(tmp_path):
    for controller in THESIS_RUNS:
        data = load_document(experiments_dir() / "tuning" / f"{controller}.toml")
        data.update(population=6, generations=2)
        data["scenario"]["duration"] = 1.0
        lines = [f"{k} = {json.dumps(v)}" for k, v in data.items() if not isinstance(v, dict)]
        lines += ["[scenario]", "duration = 1.0", "[scenario.trajectory]", 'type = "linear"']
        (tmp_path / f"{controller}.toml").write_text("\n".join(lines) + "\n")
    return tmp_path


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
