"""The residual plot's figure definition: the residuals as given on the log's time base (NaN as a gap), each
channel on its own axis, the held-out start marked, a long log cut to the point budget with its extrema."""

from __future__ import annotations

import json

import numpy as np

from wmrlab.reports.figures.identification import MAX_POINTS, residual_figure


def test_short_residuals_are_drawn_as_given_with_gaps_and_the_heldout_mark():
    t = np.arange(0.0, 1.0, 0.01)
    v, omega = np.sin(t), np.cos(t)
    v[10:15] = np.nan
    figure = residual_figure(t, {"v": v, "omega": omega}, 0.7, "run <1>")
    traces = {trace["meta"]["channel"]: trace for trace in figure["data"]}
    assert traces["v"]["x"] == t.tolist() and traces["omega"]["y"] == omega.tolist()
    assert traces["v"]["y"][10:15] == [None] * 5 and traces["v"]["y"][20] == v[20]
    assert {traces["v"]["yaxis"], traces["omega"]["yaxis"]} == {"y", "y2"}
    assert figure["layout"]["shapes"][0]["x0"] == 0.7
    assert "run &lt;1&gt;" in figure["layout"]["title"]["text"]
    json.dumps(figure, allow_nan=False)  # served as JSON as it is


def test_a_long_log_keeps_its_extrema_within_the_point_budget():
    t = np.arange(0.0, 100.0, 0.001)
    v = 0.01 * np.sin(t)
    v[54_321] = 0.5  # a spike
    figure = residual_figure(t, {"v": v, "omega": -v}, None)
    traces = {trace["meta"]["channel"]: trace for trace in figure["data"]}
    assert len(traces["v"]["x"]) <= MAX_POINTS and max(traces["v"]["y"]) == 0.5
    assert min(traces["omega"]["y"]) == -0.5 and figure["layout"]["shapes"] == []
