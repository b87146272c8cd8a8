"""`wmrlab simulate SCENARIO...`: scenarios, their metrics and optionally their time series; several files
or a glob run in one process, each result labelled by its file."""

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
    files: list[Path] = typer.Argument(..., metavar="SCENARIO", help="Scenario files (.toml or .json), "
                                      "preset:NAME (`wmrlab presets list`) or quoted glob patterns "
                                      "('runs/*.toml'); every one is checked before the first runs."),
    as_json: bool = typer.Option(False, "--json", help="Print scenario and metrics as JSON on stdout: one "
                                 "object, or for several scenarios (or a pattern) a list of them, each with "
                                 "its file."),
    output: Path | None = typer.Option(None, "--output", "-o", "--out", help="Write every channel at every "
                                       "sample to this file: .mat as `wmrlab export timeseries --format mat` "
                                       "(column vectors, run and scenario structs), .json, else CSV. For "
                                       "several scenarios the path holds {stem}, each file's name without its "
                                       "suffix: -o 'series/{stem}.csv'."),
) -> None:
    """Simulate scenarios and print their tracking metrics; several files (or a glob) run in one process.

    Each `wmrlab` command is a fresh process that loads numba and the compiled loops again (about a second);
    for loops over many runs use the Python API (`wmrlab.simulate` in a script or notebook) or the service
    (`wmrlab serve`, whose workers stay warm).
    """
    from wmrlab.cli.scenario_files import in_file, load_all
    from wmrlab.core import simulate
    from wmrlab.errors import WmrlabError

    named = [str(file) for file in files]
    scenarios = load_all(named)
    several = len(named) > 1 or [s.label for s in scenarios] != named
    outputs = _output_paths(output, [s.label for s in scenarios], several)
    documents = []
    for number, scenario in enumerate(scenarios):
        try:
            result = simulate(scenario.setup)
            if output is not None:
                path = outputs[number]
                write_output(path, _series_file(scenario.spec, result, path.suffix.lower()))
        except WmrlabError as error:
            raise in_file(scenario.label, error) from None
        document = {"scenario": scenario.spec.normalised(), "metrics": result.metrics.as_dict()}
        document["verdicts"] = [{"kind": v.kind, "text": v.text} for v in run_verdicts(document, result)]
        if as_json:
            documents.append({"file": scenario.label, **document} if several else document)
            continue
        if number:
            typer.echo()
        _print_table(scenario, result, document, scenario.label if several else None)
    if as_json:
        print_json(documents if several else documents[0])


def run_verdicts(document: dict, result) -> list:
    """The verdicts of one run (wmrlab.scenario.verdicts, as GET /api/runs/{id}/verdicts serves them)."""
    from wmrlab.scenario.verdicts import reference_top_speed, run_verdicts as verdicts

    metrics = document["metrics"]
    speed = reference_top_speed(result["t"], result["x_r"], result["y_r"])
    diverged = bool(metrics.get("diverged"))
    return verdicts(document["scenario"], metrics, diverged, metrics.get("diverged_at"), speed)


def _output_paths(output: Path | None, labels: list[str], several: bool) -> list[Path]:
    """The series file of each scenario: `output` itself for one, `{stem}` replaced by each file's stem for
    several (checked before any scenario runs)."""
    from wmrlab.errors import SpecError

    if output is None or not several:
        return [output] * len(labels)
    if "{stem}" not in str(output):
        raise SpecError("--output", str(output), "with several scenarios the path must hold {stem}, each "
                        "file's name without its suffix: -o 'series/{stem}.csv'")
    stems = [Path(label.removeprefix("preset:")).stem for label in labels]
    clash = next((stem for stem in stems if stems.count(stem) > 1), None)
    if clash is not None:
        raise SpecError("--output", str(output), f"several scenarios share the file name {clash!r}, so they "
                        "would write the same file; simulate them in separate commands")
    return [Path(str(output).replace("{stem}", stem)) for stem in stems]


def _print_table(scenario, result, document: dict, label: str | None) -> None:
    """The scenario's title (after its file, for several), the step a sampled controller runs at, one row per
    metric and the run's verdicts; divergence on stderr."""
    from wmrlab.core.gains import CONTROLLER_LABELS

    spec = scenario.spec
    title = spec.name or f"{CONTROLLER_LABELS[spec.controller]} on {spec.trajectory.type}"
    typer.echo(title if label is None else f"{label}: {title}")
    if spec.step_note() is not None:
        typer.echo(spec.step_note())
    units = {**METRIC_UNITS, **REALISM_UNITS} if result.setup.realistic else METRIC_UNITS
    rows = [[name, unit, document["metrics"][name]] for name, unit in units.items()]
    typer.echo(format_table(["metric", "unit", "value"], rows, align_left=2))
    for verdict in document["verdicts"]:
        if verdict["kind"] != "diverged":  # said on stderr below
            typer.echo(f"verdict: {verdict['text']}")
    if result.metrics.diverged:
        where = "" if label is None else f"{label}: "
        typer.echo(f"{where}diverged at t = {result.metrics.diverged_at:g} s", err=True)


def _series_file(spec, result, suffix: str) -> str | bytes:
    """The time series in the layout of `wmrlab export timeseries` for `suffix` (.mat, .json, else CSV)."""
    from wmrlab.reports.simulation_series import simulation_series

    series = simulation_series(spec, result)
    if suffix == ".mat":
        from wmrlab.reports.mat import series_mat

        return series_mat(series)
    from wmrlab.reports.timeseries import series_csv, series_json

    return series_json(series) if suffix == ".json" else series_csv(series)
