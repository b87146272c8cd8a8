"""Campaigns on the machine keep the realism metrics in their rows, summary and tables; thesis campaigns don't."""

from __future__ import annotations

import json

import numpy as np
import pytest

from wmrlab.campaigns import CampaignSpec, run_campaign
from wmrlab.campaigns.result_arrays import ResultArrays
from wmrlab.campaigns.statistics import describe, summarise
from wmrlab.core import simulate
from wmrlab.core.kernel import N_METRICS
from wmrlab.core.metrics import REALISM_METRIC_NAMES
from wmrlab.errors import SpecError
from wmrlab.reports.campaign_tables import campaign_table
from wmrlab.scenario import ScenarioSpec

MACHINE = {
    "name": "rates on the machine", "metric": "rms_epose",
    "base": {"duration": 1.0, "trajectory": {"type": "linear", "vx": 0.3, "vy": 0.4}, "robot": "thesis",
             "actuator": {"type": "dc_motor"}, "control": {"rate": 100.0}},
    "controllers": [{"controller": "bsc"}, {"controller": "bsc_npid"}],
    "vary": {"control": {"rate": {"values": [50.0, 100.0, 200.0]}}},
}
THESIS = {"base": {"duration": 1.0}, "vary": {"disturbance": {"amplitude": {"values": [0.0, 5.0]}}}}


@pytest.fixture(scope="module")
def machine():
    return run_campaign(CampaignSpec.parse(MACHINE))


def test_each_rows_realism_metrics_are_its_simulations(machine):
    assert machine.arrays.realistic
    for sample in range(machine.arrays.samples):
        for slot in range(2):
            document = json.loads(json.dumps(machine.scenario(sample, slot)))
            single = simulate(ScenarioSpec.parse(document).to_setup()).metrics.as_dict()
            assert set(REALISM_METRIC_NAMES) <= set(single)
            assert machine.arrays.sample_metrics(slot, sample) == single, (sample, slot)


def test_the_summary_describes_the_realism_metrics_over_the_converged_runs(machine):
    summary = machine.summary()
    for slot, entry in enumerate(summary["controllers"]):
        converged = ~machine.arrays.diverged(slot)
        for name in REALISM_METRIC_NAMES:
            assert entry["statistics"][name] == describe(machine.arrays.metric(slot, name)[converged])
    peak = summarise(machine.arrays, "peak_current")
    assert peak["metric"] == "peak_current" and peak["points"][0]["max"][0] is not None


def test_the_tables_show_what_the_machine_costs(machine):
    summary = machine.summary()
    table = campaign_table("summary", summary, name="m")
    keys = [c.key for c in table.columns]
    assert "max_peak_current" in keys and "mean_electrical_energy" in keys
    row = table.rows[1]
    assert row.cells[keys.index("max_peak_current")] == summary["controllers"][1]["statistics"]["peak_current"]["max"]
    samples = campaign_table("samples", summary, list(machine.arrays.rows()))
    keys = [c.key for c in samples.columns]
    assert set(REALISM_METRIC_NAMES) <= set(keys)
    first = samples.rows[0].cells
    assert first[keys.index("electrical_energy")] == machine.arrays.sample_metrics(0, 0)["electrical_energy"]


def test_a_thesis_campaign_keeps_the_thesis_layout():
    result = run_campaign(CampaignSpec.parse(THESIS))
    assert result.arrays.metrics.shape[2] == N_METRICS and not result.arrays.realistic
    assert not set(REALISM_METRIC_NAMES) & set(result.arrays.sample_metrics(0, 0))
    summary = result.summary()
    assert not set(REALISM_METRIC_NAMES) & set(summary["controllers"][0]["statistics"])
    assert "max_peak_current" not in [c.key for c in campaign_table("summary", summary).columns]
    samples = campaign_table("samples", summary, list(result.arrays.rows()))
    assert not set(REALISM_METRIC_NAMES) & {c.key for c in samples.columns}
    with pytest.raises(SpecError, match="metric"):
        summarise(result.arrays, "peak_current")


def test_stored_records_read_back_with_the_realism_columns(machine):
    arrays = machine.arrays
    back = ResultArrays.from_records(arrays.layout(), list(arrays.sample_records()), list(arrays.metric_records()))
    assert back.realistic and np.array_equal(back.metrics, arrays.metrics, equal_nan=True)
    assert summarise(back, "rms_epose") == machine.summary()
