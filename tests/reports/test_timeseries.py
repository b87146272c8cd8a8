"""Time series exports: CSV and JSON read back bit for bit; the .mat loads in scipy as MATLAB would see it."""

from __future__ import annotations

import csv
import io
import json
import math

import numpy as np
import pytest
from scipy.io import loadmat

from wmrlab.core import simulate
from wmrlab.core.simulate import CHANNELS
from wmrlab.errors import SpecError
from wmrlab.reports import ChannelSeries, series_csv, series_json, series_mat
from wmrlab.reports.timeseries import check_timeseries_format
from wmrlab.scenario import ScenarioSpec


@pytest.fixture(scope="module")
def run_series() -> ChannelSeries:
    spec = ScenarioSpec.parse({"controller": "bsc_npid", "name": "eight & co", "duration": 0.5,
                               "trajectory": {"type": "eight"}, "initial_pose": [1.0, 2.0, math.pi / 2]})
    result = simulate(spec.to_setup())
    run = {"id": 3, "name": spec.name, "controller": spec.controller, "gains": spec.full_gains(),
           "metrics": result.metrics.as_dict(), "scenario_hash": "ab" * 32, "tags": ["a", "b"]}
    return ChannelSeries(CHANNELS, result.series, run=run, scenario=spec.normalised())


def test_csv_reads_back_bit_for_bit(run_series):
    rows = list(csv.reader(io.StringIO(series_csv(run_series))))
    assert tuple(rows[0]) == CHANNELS
    back = np.array(rows[1:], dtype=float)
    assert back.shape == run_series.values.shape == (501, 18)
    assert np.array_equal(back, run_series.values)


def test_csv_with_a_precision_rounds_every_value(run_series):
    rows = list(csv.reader(io.StringIO(series_csv(run_series, precision=3))))
    assert all(len(cell.split(".")[1]) == 3 for cell in rows[1])
    assert [[float(c) for c in row] for row in rows[1:]] == [[round(v, 3) for v in row]
                                                             for row in run_series.values.tolist()]


def test_json_holds_channels_units_and_values(run_series):
    doc = json.loads(series_json(run_series.select("x,y,e_pose")))
    assert doc["channels"] == ["t", "x", "y", "e_pose"] and doc["samples"] == 501
    assert doc["units"] == {"t": "s", "x": "m", "y": "m", "e_pose": "m"}
    assert np.array_equal(doc["series"]["x"], run_series.column("x"))
    assert np.allclose(doc["series"]["e_pose"], np.hypot(run_series.column("e_x"), run_series.column("e_y")))


def test_mat_loads_back_with_column_vectors_and_metadata(run_series, tmp_path):
    path = tmp_path / "run.mat"
    path.write_bytes(series_mat(run_series))
    mat = loadmat(path, squeeze_me=False, struct_as_record=False)
    n = run_series.values.shape[0]
    for i, channel in enumerate(CHANNELS):
        assert mat[channel].shape == (n, 1) and mat[channel].dtype == np.float64
        assert np.array_equal(mat[channel][:, 0], run_series.values[:, i])
    assert mat["e_pose"].shape == (n, 1)
    assert [c[0][0] for c in mat["channels"]] == list(CHANNELS)
    units = mat["units"][0, 0]
    assert units.theta[0] == "rad" and units.tau_r[0] == "N·m"
    run = mat["run"][0, 0]
    assert run.controller[0] == "bsc_npid" and run.id[0, 0] == 3
    assert run.gains[0, 0].kx[0, 0] == run_series.run["gains"]["kx"]
    assert run.metrics[0, 0].rms_epose[0, 0] == run_series.run["metrics"]["rms_epose"]
    scenario = mat["scenario"][0, 0]
    assert scenario.trajectory[0, 0].type[0] == "eight"
    assert scenario.initial_pose.shape == (1, 3) and scenario.dt[0, 0] == 0.001
    assert scenario.plant.shape == (0, 0)  # None -> []


def test_mat_bytes_are_stable_and_name_wmrlab(run_series):
    first, second = series_mat(run_series), series_mat(run_series)
    assert first == second
    assert first.startswith(b"MATLAB 5.0 MAT-file") and b"wmrlab" in first[:116]


def test_unknown_channels_and_formats_are_errors(run_series):
    with pytest.raises(SpecError, match="channels: got 'z'; allowed: t, x, y"):
        run_series.select("x,z")
    with pytest.raises(SpecError, match="format: got 'latex'; a time series is exported as one of: csv, json, mat"):
        check_timeseries_format("latex")


def test_golden_series(golden):
    t = np.array([0.0, 0.001, 0.002])
    values = np.column_stack([t, np.sin(t), np.cos(t), -t / 3, [math.nan, 1e-12, 2.5e8]])
    series = ChannelSeries(("t", "x", "y", "theta", "tau_r"), values, run={"id": 1})
    golden("timeseries.csv", series_csv(series))
    golden("timeseries-precision-6.csv", series_csv(series, precision=6))
    golden("timeseries.json", series_json(series))
