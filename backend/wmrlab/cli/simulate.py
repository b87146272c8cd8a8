"""`wmrlab simulate FILE`: one scenario, its metrics and optionally its time series."""

from __future__ import annotations

from pathlib import Path

import typer

from wmrlab.cli.output import format_table, print_json, write_output

METRIC_UNITS = {
    "rms_ex": "m", "rms_ey": "m", "rms_eth": "rad", "rms_epose": "m", "itae": "", "iae": "", "ise": "",
    "peak_epose": "m", "peak_epose_time": "s", "settling_time": "s", "peak_torque": "N·m",
    "control_energy": "N²·m²·s",
}
REALISM_UNITS = {
    "peak_current": "A", "peak_voltage": "V", "electrical_energy": "J", "torque_limit_time": "",
    "current_limit_time": "", "voltage_limit_time": "",
}


def simulate_command(
    file: Path = typer.Argument(..., metavar="SCENARIO", help="Scenario file (.toml or .json) or "
                                "preset:NAME (`wmrlab presets list`)."),
    as_json: bool = typer.Option(False, "--json", help="Print scenario and metrics as JSON on stdout."),
    output: Path | None = typer.Option(None, "--output", "-o", "--out", help="Write every channel at every "
                                       "sample to this file: .mat as `wmrlab export timeseries --format mat` "
                                       "(column vectors, run and scenario structs), .json, else CSV."),
) -> None:
    """Simulate one scenario and print its tracking metrics."""
    from wmrlab.core import simulate
    from wmrlab.core.gains import CONTROLLER_LABELS
    from wmrlab.scenario import load_scenario

    spec = load_scenario(file)
    result = simulate(spec.to_setup())
    if output is not None:
        write_output(output, _series_file(spec, result, output.suffix.lower()))
    metrics = result.metrics.as_dict()
    if as_json:
        print_json({"scenario": spec.normalised(), "metrics": metrics})
        return
    title = spec.name or f"{CONTROLLER_LABELS[spec.controller]} on {spec.trajectory.type}"
    typer.echo(title)
    units = {**METRIC_UNITS, **REALISM_UNITS} if result.setup.realistic else METRIC_UNITS
    rows = [[name, unit, metrics[name]] for name, unit in units.items()]
    typer.echo(format_table(["metric", "unit", "value"], rows, align_left=2))
    if result.metrics.diverged:
        typer.echo(f"diverged at t = {result.metrics.diverged_at:g} s", err=True)


def _series_file(spec, result, suffix: str) -> str | bytes:
    """The time series in the layout of `wmrlab export timeseries` for `suffix` (.mat, .json, else CSV)."""
    from wmrlab.reports.simulation_series import simulation_series

    series = simulation_series(spec, result)
    if suffix == ".mat":
        from wmrlab.reports.mat import series_mat

        return series_mat(series)
    from wmrlab.reports.timeseries import series_csv, series_json

    return series_json(series) if suffix == ".json" else series_csv(series)
