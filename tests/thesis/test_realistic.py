"""`reproduce --realistic`: Tables 5.10–5.15's runs on the machine, with the thesis's and with tuned gains."""

import pytest

from wmrlab.thesis import realistic
from wmrlab.core.simulate import simulate
from wmrlab.paths import experiments_dir
from wmrlab.scenario import load_scenario
from wmrlab.core.limits import LOST_TRACKING_EPOSE
from wmrlab.reports import render
from wmrlab.thesis.realistic_tables import realistic_tables

MODERATE = {"bsc": {"kx": 2.0, "ky": 4.0, "kth": 3.0, "k1": 8.0, "k2": 8.0},
            "bsc_pid": {"kx": 2.0, "ky": 4.0, "kth": 3.0, "kp1": 8.0, "ki1": 0.5, "kd1": 0.2, "kp2": 8.0,
                        "ki2": 0.5, "kd2": 0.2}}
MODERATE["bsc_npid"] = MODERATE["bsc_pid"]


def test_every_comparison_run_on_the_machine_with_both_gains(monkeypatch):
    monkeypatch.setattr(realistic, "tune_for_the_machine", lambda controller, rate: MODERATE[controller])
    result = realistic.reproduce_realistic(rate=50.0)
    assert {r.table for r in result.rows} == set(realistic.COMPARISON_TABLES)
    assert {r.gains for r in result.rows} == {"thesis", "tuned"}
    row = next(r for r in result.rows if r.table == "5.13" and r.controller == "bsc_pid" and r.gains == "tuned")
    spec = load_scenario(experiments_dir() / "thesis" / "linear-origin-bsc_pid.toml")
    machine = realistic.on_the_machine(spec, 50.0, MODERATE["bsc_pid"]).to_setup()
    assert machine.actuator.is_motor and machine.control.rate == 50.0 and machine.robot.torque_limit == 20.45
    assert row.rms_epose == simulate(machine).metrics.rms_epose
    for r in result.rows:  # the motors' current limit bounds every run's current
        assert r.peak_current <= 4.0 + 1e-9
    for table in realistic.COMPARISON_TABLES:
        tracking = [r for r in result.rows if r.table == table and r.gains == "thesis" and r.tracks]
        assert result.ranking(table, "thesis") == [r.label for r in sorted(tracking, key=lambda r: r.rms_epose)]
    for r in result.rows:  # tracking: neither diverged nor ending beyond the lost-tracking bound
        assert r.tracks == (not r.diverged and r.final_epose <= LOST_TRACKING_EPOSE)
        assert r.lost_tracking == (not r.diverged and r.final_epose > LOST_TRACKING_EPOSE)


def test_the_machine_tuning_presets_are_the_thesis_budget():
    for controller in ("bsc", "bsc_pid", "bsc_npid"):
        from wmrlab.tuning.loading import load_tuning_spec

        spec = load_tuning_spec(experiments_dir() / "tuning" / "machine" / f"{controller}.toml")
        assert spec.population * spec.total_generations == 900
        setup = spec.scenarios[0][0].to_setup()
        assert setup.actuator.is_motor and setup.control.rate == 100.0 and setup.duration == 10.0
        assert spec.objective == "rms_epose"


def _row(table: str, controller: str, gains: str, rms_epose: float, diverged: bool = False,
         final_epose: float = 0.01) -> realistic.RealisticRow:
    return realistic.RealisticRow(
        table=table, controller=controller, label=controller.upper(), trajectory="linear",
        initial_pose=[0.0, 0.0, 0.0], gains=gains, rms_epose=rms_epose, diverged=diverged,
        diverged_at=0.25 if diverged else None, peak_current=3.5, electrical_energy=120.0, torque_limit_time=0.5,
        current_limit_time=0.25, rms_ex=0.1, rms_ey=0.2, rms_eth=0.3, peak_voltage=24.0, voltage_limit_time=0.125,
        scenario="x.toml", final_epose=final_epose)


def test_the_printed_ranking_holds_only_when_every_controller_tracks_in_its_order():
    rows = [_row("5.10", "bsc_npid", "thesis", 0.1), _row("5.10", "bsc", "thesis", 0.2),
            _row("5.10", "bsc_npid", "tuned", 0.3), _row("5.10", "bsc", "tuned", 0.2, final_epose=0.9),
            _row("5.11", "bsc_npid", "thesis", 0.1, diverged=True), _row("5.11", "bsc", "thesis", 0.2)]
    printed = {"5.10": ["BSC_NPID", "BSC"], "5.11": ["BSC_NPID", "BSC"]}
    result = realistic.RealisticReproduction(rate=50.0, rows=rows, tuned_gains={}, printed_rankings=printed)
    assert result.holds("5.10", "thesis") is True
    assert result.ranking("5.10", "tuned") == ["BSC_NPID"] and result.holds("5.10", "tuned") is False  # BSC lost
    assert result.ranking("5.11", "thesis") == ["BSC"] and result.holds("5.11", "thesis") is False
    assert result.holds("5.11", "tuned") is None and result.holds("5.12", "thesis") is None


def test_the_tables_in_the_thesis_layout_leave_a_diverged_runs_rms_empty():
    rows = [_row("5.13", "bsc_npid", "thesis", 0.1, diverged=True), _row("5.13", "bsc_pid", "thesis", 0.2)]
    result = realistic.RealisticReproduction(rate=50.0, rows=rows, tuned_gains={"bsc_pid": {"kx": 1.5}},
                                             printed_rankings={"5.13": ["BSC_NPID", "BSC_PID"]})
    comparison, ranking, gains = realistic_tables(result)
    keys = [c.key for c in comparison.columns]
    diverged, tracking = comparison.rows
    assert diverged.cells[keys.index("status")] == "diverged at 0.25 s"
    assert diverged.cells[keys.index("rms_epose")] is None and tracking.cells[keys.index("rms_epose")] == 0.2
    assert diverged.cells[keys.index("peak_current")] == 3.5  # the costs up to the divergence stay
    assert ranking.rows[3].cells[:4] == ("5.13", "BSC_NPID < BSC_PID", "BSC_PID", "changes")
    assert [c.key for c in gains.columns] == ["gain", "bsc_pid_tuned", "bsc_pid_thesis"]
    text = render([comparison, ranking, gains], "markdown")
    assert "Table 5.13 on the machine" in text and "50 Hz" in text


def test_reproduce_realistic_prints_the_dashboards_tables(monkeypatch):
    from tests.cli_runner import cli_runner
    from wmrlab.cli.main import app

    monkeypatch.setattr(realistic, "tune_for_the_machine", lambda controller, rate: MODERATE[controller])
    expected = render(realistic_tables(realistic.reproduce_realistic(rate=50.0)), "latex")
    result = cli_runner().invoke(app, ["reproduce", "--realistic", "--rate", "50", "--format", "latex"])
    assert result.exit_code == 0, result.output
    assert result.stdout.strip() == expected.strip()
    text = cli_runner().invoke(app, ["reproduce", "--realistic", "--rate", "50"]).stdout
    assert "thesis (printed)" in text and "Ranking by RMS e_pose of the controllers that track" in text
