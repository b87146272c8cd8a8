"""Figure definitions built from stored runs: every plotted sample is a stored sample, windows cut exactly,
user text reaches Plotly escaped, sizes are the printed ones."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tests.reports.stored import populate
from wmrlab.db import Database
from wmrlab.db.repositories import RunStore
from wmrlab.errors import SpecError
from wmrlab.reports.figures.catalog import check_kinds, run_figures, tuning_figure
from wmrlab.reports.figures.render import FigureSize, for_print
from wmrlab.reports.figures.runs import FigureRun, styled
from wmrlab.reports.figures.style import plotly_text
from wmrlab.reports.figures.window import TimeWindow
from wmrlab.db.selection import stored_runs, tuning_for
from wmrlab.records.selection import RunSelection


@pytest.fixture(scope="module")
def stored(tmp_path_factory):
    return populate(tmp_path_factory.mktemp("figures") / "wmrlab.sqlite")


@pytest.fixture(scope="module")
def db(stored):
    database = Database(stored.url)
    yield database
    database.dispose()


def _stored_series(db, run_id):
    channels, values = RunStore(db).series(run_id)
    return {c: values[:, i] for i, c in enumerate(channels)}


def test_every_plotted_sample_is_a_stored_sample_and_the_extrema_are_kept(db, stored):
    figures = run_figures(stored_runs(db, RunSelection(runs=tuple(stored.eight_runs))), max_points=200)
    for trace in figures["errors"]["data"]:
        if trace["meta"]["role"] != "run" or trace["meta"]["panel"] != "e_y [m]":
            continue
        full = _stored_series(db, trace["meta"]["run"])
        rows = np.searchsorted(full["t"], trace["x"])
        assert np.array_equal(full["t"][rows], trace["x"])  # on the stored time grid
        assert np.array_equal(full["e_y"][rows], trace["y"])
        assert len(trace["x"]) <= 200 < len(full["t"])
        assert max(trace["y"]) == full["e_y"].max() and min(trace["y"]) == full["e_y"].min()
    path = figures["path"]["data"]
    assert [t["meta"]["role"] for t in path][-1] == "reference"  # drawn last: above the paths
    first = next(t for t in path if t["meta"]["role"] == "run")
    assert (first["x"][0], first["y"][0]) == (1.0, 2.0)  # EIGHT starts at [1, 2, π/2]


def test_e_pose_and_the_disturbance_are_derived_from_the_stored_channels(db, stored):
    figures = run_figures(stored_runs(db, RunSelection(runs=tuple(stored.linear_runs))), kinds=["errors"], max_points=5000)
    for trace in figures["errors"]["data"]:
        if trace["meta"]["panel"] == "e_pose [m]":
            full = _stored_series(db, trace["meta"]["run"])
            assert trace["y"] == pytest.approx(np.hypot(full["e_x"], full["e_y"]).tolist(), abs=0)


def test_a_time_window_cuts_the_samples_and_sets_the_time_axis(db, stored):
    window = TimeWindow(1.0, 2.5)
    figures = run_figures(stored_runs(db, RunSelection(runs=tuple(stored.eight_runs))), window=window)
    for kind in ("errors", "velocities", "torques"):
        layout = figures[kind]["layout"]
        assert layout["xaxis"]["range"] == [1.0, 2.5]
        assert "1 s ≤ t ≤ 2.5 s" in layout["title"]["text"]
        for trace in figures[kind]["data"]:
            assert 1.0 <= min(trace["x"]) and max(trace["x"]) <= 2.5
    full = _stored_series(db, stored.eight_runs[0])
    inside = full["x"][(full["t"] >= 1.0) & (full["t"] <= 2.5)]
    path = next(t for t in figures["path"]["data"] if t["meta"].get("run") == stored.eight_runs[0])
    assert path["x"][0] == inside[0] and path["x"][-1] == inside[-1]


@pytest.mark.parametrize("start, end, field", [(-1.0, None, "t0"), (2.0, 1.0, "t1"), (math.nan, None, "t0")])
def test_a_bad_window_names_its_field(start, end, field):
    with pytest.raises(SpecError) as err:
        TimeWindow(start, end)
    assert err.value.field == field


def test_kinds_are_checked_by_name():
    assert check_kinds("all") == ["path", "errors", "velocities", "torques", "machine", "convergence", "pareto"]
    assert check_kinds("torques,path,torques") == ["torques", "path"]
    with pytest.raises(SpecError, match="allowed: path, errors"):
        check_kinds("bode")


def test_user_text_reaches_plotly_as_text():
    label = '<a href="https://example.org">click</a> & <b>bold</b>'
    assert plotly_text(label) == '&lt;a href="https://example.org"&gt;click&lt;/a&gt; &amp; &lt;b&gt;bold&lt;/b&gt;'
    run = FigureRun(id=1, controller="bsc", series={})
    (styled_run,) = styled([run], [label])
    assert "<" not in styled_run.label and ">" not in styled_run.label


def test_runs_of_one_controller_share_its_colour_and_differ_by_dash():
    runs = [FigureRun(id=i, controller=c, series={}, tuning_id=t)
            for i, c, t in ((1, "bsc", None), (2, "bsc_npid", None), (3, "bsc", 4))]
    a, b, c = styled(runs)
    assert a.colour == c.colour != b.colour and a.dash != c.dash
    assert (a.label, b.label, c.label) == ("BSC #1", "BSC+NPID", "BSC #3 (tuning 4)")


def test_the_convergence_figure_is_the_stored_history(db, stored):
    figure = tuning_figure(tuning_for(db, tuning=stored.tuning_id))
    best = next(t for t in figure["data"] if t["name"] == "best")
    history = [g for g in __import__("wmrlab.db.repositories", fromlist=["TuningStore"]).TuningStore(db)
               .get(stored.tuning_id).history]
    assert best["x"] == [g.generation for g in history] and best["y"] == [g.best for g in history]
    assert all(b >= a for a, b in zip(best["y"][1:], best["y"]))  # elitism: the best never gets worse


@pytest.mark.parametrize("width, px", [("single", 336), ("double", 687), (100, 378)])
def test_printed_sizes_are_css_pixels_at_96_per_inch(width, px):
    size = FigureSize(width)
    assert size.pixels("path")[0] == px == round(size.width_mm / 25.4 * 96)
    assert FigureSize(width, height_mm=50).pixels("errors")[1] == round(50 / 25.4 * 96)


def test_a_bad_size_names_its_field():
    for kwargs, field in (({"width": "triple"}, "width"), ({"width": 5}, "width"),
                          ({"height_mm": 1}, "height"), ({"dpi": 10}, "dpi")):
        with pytest.raises(SpecError) as err:
            FigureSize(**kwargs)
        assert err.value.field == field


def test_print_layout_sets_text_at_eight_points(db, stored):
    figure = run_figures(stored_runs(db, RunSelection(runs=tuple(stored.linear_runs))), kinds=["torques"])["torques"]
    printed = for_print(figure, 336)
    assert printed["layout"]["font"]["size"] == pytest.approx(8 * 96 / 72)
    assert printed["data"] == figure["data"] and figure["layout"]["font"]["size"] == 12  # the page's is untouched


def test_the_dash_follows_the_scenario_and_starts_from_one_pose_are_labelled_once(db, stored):
    ids = stored.linear_runs + stored.eight_runs  # two controllers on LINEAR, three on EIGHT
    figures = run_figures(stored_runs(db, RunSelection(runs=tuple(ids))), kinds=["path"])
    runs = {t["meta"]["run"]: t for t in figures["path"]["data"] if t["meta"]["role"] == "run"}
    assert {runs[i]["line"]["dash"] for i in stored.linear_runs} == {"solid"}
    assert {runs[i]["line"]["dash"] for i in stored.eight_runs} == {"dash"}
    starts = {(a["x"], a["y"]) for a in figures["path"]["layout"]["annotations"]}
    assert len(figures["path"]["layout"]["annotations"]) == len(starts) == 2  # [0, 0] and [1, 2]


def test_the_motors_figure_draws_only_the_runs_with_currents_and_voltages():
    from wmrlab.reports.figures.compare import machine_figure

    t = np.linspace(0.0, 1.0, 11)
    plain = FigureRun(1, "bsc", {"t": t})
    motor = FigureRun(2, "bsc", {"t": t, **{c: np.full_like(t, k) for k, c in enumerate(("i_r", "i_l", "u_r", "u_l"))}})
    assert machine_figure(styled([plain]))["data"] == []
    traces = machine_figure(styled([plain, motor]))["data"]
    assert [(tr["meta"]["run"], tr["meta"]["panel"]) for tr in traces] == [
        (2, "i_r [A]"), (2, "i_l [A]"), (2, "u_r [V]"), (2, "u_l [V]")]
    assert [tr["y"][0] for tr in traces] == [0.0, 1.0, 2.0, 3.0]
