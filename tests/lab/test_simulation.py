"""wmrlab.simulate: the same numbers as the core and the command line, as a DataFrame, a .mat and figures."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.io import loadmat
from tests.cli_runner import cli_runner

import wmrlab
from wmrlab.reports.figures.style import FONT_FAMILY
from wmrlab.cli.main import app
from wmrlab.core import simulate as core_simulate
from wmrlab.core.simulate import CHANNELS
from wmrlab.lab import MissingExtraError, Simulation
from wmrlab.paths import experiments_dir
from wmrlab.scenario import load_scenario

SHORT = {"controller": "bsc_npid", "duration": 2.0, "trajectory": {"type": "eight"},
         "disturbance": {"amplitude": 2.0, "frequency": 2.0}}


def test_import_wmrlab_is_cheap_and_the_api_comes_on_first_use():
    probe = ("import sys, wmrlab; heavy = [m for m in ('numpy', 'numba', 'scipy', 'pydantic', 'pandas') "
             "if m in sys.modules]; print(heavy, callable(wmrlab.simulate))")
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, timeout=120)
    assert done.stdout.strip() == "[] True", done.stderr
    assert {"simulate", "tune", "campaign", "presets", "preset", "connect", "open"} <= set(dir(wmrlab))
    with pytest.raises(AttributeError):
        wmrlab.no_such_thing  # noqa: B018


def test_every_kind_of_input_gives_the_core_s_result():
    path = experiments_dir() / "thesis" / "linear-origin-bsc.toml"
    expected = core_simulate(load_scenario(path).to_setup()).metrics.as_dict()
    for source in (path, str(path), "thesis/linear-origin-bsc", "preset:thesis/linear-origin-bsc",
                   load_scenario(path), wmrlab.preset("thesis/linear-origin-bsc")):
        assert dict(wmrlab.simulate(source).metrics) == expected, source
    assert dict(wmrlab.simulate(load_scenario(path).model_dump()).metrics) == expected


def test_controller_and_gains_replace_the_scenario_s():
    run = wmrlab.simulate(SHORT, controller="bsc", gains={"kx": 12.0})
    spec = load_scenario_dict({**SHORT, "controller": "bsc", "gains": {"kx": 12.0}})
    assert run.controller == "bsc" and run.gains["kx"] == 12.0
    assert dict(run.metrics) == core_simulate(spec.to_setup()).metrics.as_dict()


def load_scenario_dict(data):
    from wmrlab.scenario import ScenarioSpec

    return ScenarioSpec.parse(data)


def test_to_pandas_is_indexed_by_time_with_units():
    run = wmrlab.simulate(SHORT)
    frame = run.to_pandas()
    series = run.result.series
    assert frame.index.name == "t" and np.array_equal(frame.index.to_numpy(), series[:, 0])
    assert list(frame.columns) == [c for c in CHANNELS if c != "t"] + ["e_pose"]
    for i, channel in enumerate(CHANNELS[1:], start=1):
        assert np.array_equal(frame[channel].to_numpy(), series[:, i])
    np.testing.assert_allclose(frame["e_pose"], np.hypot(frame["e_x"], frame["e_y"]))
    assert frame.attrs["units"]["e_pose"] == "m" and frame.attrs["units"]["tau_r"] == "N·m"


def test_without_pandas_the_error_names_the_extra(monkeypatch):
    monkeypatch.setitem(sys.modules, "pandas", None)  # import pandas raises ImportError
    run = wmrlab.simulate(SHORT)
    with pytest.raises(MissingExtraError, match=r"pip install 'wmrlab\[notebook\]'"):
        run.to_pandas()


def test_to_mat_writes_the_bytes_of_simulate_output_mat(tmp_path):
    source = tmp_path / "short.toml"
    source.write_text('controller = "bsc_npid"\nduration = 2.0\n[trajectory]\ntype = "eight"\n'
                      '[disturbance]\namplitude = 2.0\nfrequency = 2.0\n')
    by_api = wmrlab.simulate(source).to_mat(tmp_path / "api.mat")
    assert cli_runner().invoke(app, ["simulate", str(source), "-o", str(tmp_path / "cli.mat")]).exit_code == 0
    assert by_api.read_bytes() == (tmp_path / "cli.mat").read_bytes()
    mat = loadmat(by_api)
    t = mat["t"][:, 0]
    np.testing.assert_allclose(mat["tau_d"][:, 0], 2.0 * np.sin(2.0 * t))  # τ_d = A sin(f t)


def _dashboard_colours(tmp_path) -> dict[str, str]:
    """The colours the dashboard draws: it reads them from /api/controllers, which serves the registry's."""
    from fastapi.testclient import TestClient

    from tests.api.conftest import api_settings
    from wmrlab.api import create_app

    with TestClient(create_app(api_settings(tmp_path / "colours.sqlite"), dispatch=False)) as client:
        return {c["name"]: c["colour"] for c in client.get("/api/controllers").json()}


@pytest.mark.parametrize("kind, panels", [("path", 1), ("errors", 4), ("velocities", 2), ("torques", 2)])
def test_figures_use_the_dashboard_s_colour_per_controller(kind, panels, tmp_path):
    runs = [wmrlab.simulate(SHORT, controller=c) for c in ("bsc", "bsc_pid", "bsc_npid")]
    fig = wmrlab.plot(runs, kind)
    colours = _dashboard_colours(tmp_path)
    per_run = [t for t in fig.data if t.name in ("BSC", "BSC+PID", "BSC+NPID")]
    assert {t.name: t.line.color for t in per_run} == {
        "BSC": colours["bsc"], "BSC+PID": colours["bsc_pid"], "BSC+NPID": colours["bsc_npid"]}
    assert len(per_run) == 3 * panels
    first = next(t for t in fig.data if t.name == "BSC+NPID")
    if kind == "path":
        np.testing.assert_array_equal(first.x, runs[2].channel("x"))
        assert any(t.name == "reference" and t.line.dash == "dash" for t in fig.data)
    else:
        np.testing.assert_array_equal(first.x, runs[2].channel("t"))
    if kind == "torques":
        assert any(t.name == "τ_d = 2·sin(2 t)" for t in fig.data)
    assert fig.layout.font.family == FONT_FAMILY  # the one style of the page and the exports


def test_repeats_of_one_controller_keep_its_colour_and_differ_by_dash():
    runs = [wmrlab.simulate(SHORT), wmrlab.simulate(SHORT, gains={"kx": 20.0})]
    fig = runs[0].plot("path", runs[1])
    traces = [t for t in fig.data if t.name.startswith("BSC+NPID")]
    assert [t.name for t in traces] == ["BSC+NPID #1", "BSC+NPID #2"]
    assert traces[0].line.color == traces[1].line.color and traces[0].line.dash != traces[1].line.dash
    with pytest.raises(Exception, match="allowed: path, errors, velocities, torques"):
        runs[0].plot("bode")


def test_the_result_is_read_only_and_says_what_it_is():
    run = wmrlab.simulate(SHORT)
    assert isinstance(run, Simulation) and "bsc_npid" in repr(run)
    with pytest.raises(TypeError):
        run.metrics["rms_epose"] = 0.0  # type: ignore[index]
    assert Path(wmrlab.presets("scenario")[0].path).is_file()
