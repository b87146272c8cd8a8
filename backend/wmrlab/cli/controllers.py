"""`wmrlab controllers`: every installed controller, where it comes from, and the plug-ins refused."""

from __future__ import annotations

import typer

from wmrlab.cli.output import format_table, print_json


def controllers_command(
    json_output: bool = typer.Option(False, "--json", help="One JSON object: controllers and refused plug-ins."),
) -> None:
    """List the built-in and plug-in controllers (entry-point group wmrlab.controllers) with their gains."""
    from wmrlab.core import controllers

    installed = controllers.all()
    refused = controllers.refused_plugins()
    if json_output:
        print_json({"controllers": [{"name": c.name, "label": c.label, "source": c.source,
                                     "gains": list(c.gain_names), "equations": list(c.equations),
                                     "compiled": c.compiled}
                                    for c in installed],
                    "refused": [r.as_dict() for r in refused]})
        return
    rows = [[c.name, c.label, c.source, " ".join(c.gain_names)] for c in installed]
    typer.echo(format_table(["name", "label", "from", "gains"], rows, align_left=4))
    for c in installed:
        if not c.compiled:
            typer.echo(f"{c.name}: runs in Python outside the compiled loop (slower)")
    for plugin in refused:
        typer.echo(plugin.line())
