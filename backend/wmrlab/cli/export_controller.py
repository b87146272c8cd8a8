"""`wmrlab export controller SOURCE --language c -o DIR` (wmr_controller.h, wmr_controller.c) and
`--format ros2-params|json -o FILE`: a scenario's, a stored run's or a tuning's controller for the robot."""

from __future__ import annotations

import sys
from pathlib import Path

import typer

from wmrlab.cli.output import write_output
from wmrlab.errors import SpecError

KINDS = ("c", "ros2-params", "json")


def controller_command(
    source: str | None = typer.Argument(None, help="A scenario file or preset name; or --run / --tuning."),
    language: str | None = typer.Option(None, "--language", help="c: wmr_controller.h and .c into -o DIR."),
    fmt: str | None = typer.Option(None, "--format", help="ros2-params (a ROS 2 parameter file, YAML) or json."),
    output_kind: str = typer.Option("torque", "--output",
                                    help="What the law returns: torque (N·m) or wheel_speed (rad/s setpoints)."),
    destination: Path | None = typer.Option(None, "-o", help="The directory (C) or file (parameters); parameters "
                                                             "go to stdout without it."),
    node: str = typer.Option("wmr_controller", "--node", help="The ROS 2 node the parameters are for."),
    run: int | None = typer.Option(None, "--run", help="A stored run's controller (its scenario and gains)."),
    tuning: int | None = typer.Option(None, "--tuning", help="A stored tuning's best gains on its first scenario."),
    db: str | None = typer.Option(None, "--db", help="Database URL for --run / --tuning (default: the service's)."),
) -> None:
    """A controller as it runs on the robot: C99 (libm only, no allocation) with its gains, nominal model and
    period as named constants, or its parameters for a ROS 2 node or as JSON."""
    from wmrlab.deploy import scenario_runtime, stored_runtime

    kind = _kind(language, fmt)
    if (source is None) == (run is None and tuning is None):
        raise SpecError("SOURCE", source, "give a scenario file or preset name, or --run ID / --tuning ID")
    if source is not None:
        runtime = scenario_runtime(source, output=output_kind)
    else:
        from wmrlab.cli.export import _source

        runtime = stored_runtime(_source(db, None), run=run, tuning=tuning, output=output_kind)
    if kind == "c":
        _write_c(runtime, destination)
        return
    from wmrlab.deploy.parameters import json_parameters, ros2_parameters

    text = ros2_parameters(runtime, node) if kind == "ros2-params" else json_parameters(runtime)
    if destination is None:
        sys.stdout.write(text)
    else:
        write_output(destination, text, option="-o")
        typer.echo(f"wrote {destination} ({len(text.encode())} bytes)", err=True)


def _kind(language: str | None, fmt: str | None) -> str:
    if language is not None and fmt is not None:
        raise SpecError("--format", fmt, "give either --language c or --format, not both")
    if language is not None and language != "c":
        raise SpecError("--language", language, "allowed: c")
    kind = language or fmt
    if kind not in KINDS:
        raise SpecError("--format", kind, f"allowed: {', '.join(KINDS)} (or --language c)")
    return kind


def _write_c(runtime, destination: Path | None) -> None:
    from wmrlab.deploy.c_export import export_c

    if destination is None:
        raise SpecError("-o", None, "the C export is two files: name their directory with -o DIR")
    files = export_c(runtime).files()
    if destination.exists() and not destination.is_dir():
        raise SpecError("-o", str(destination), "a directory (the C export writes wmr_controller.h and .c)")
    destination.mkdir(parents=True, exist_ok=True)
    for name, text in files.items():
        write_output(destination / name, text, option="-o")
    typer.echo(f"wrote {', '.join(str(destination / name) for name in files)}", err=True)
