"""`wmrlab presets list | show NAME | copy NAME DEST`: the scenario, tuning and campaign files shipped with wmrlab.

Any command that takes such a file takes `preset:NAME` as well; `copy` puts one where it can be edited, with
its references to other presets (a tuning's scenario, a campaign's base) rewritten as `preset:…` so that the
copy still finds them.
"""

from __future__ import annotations

import json
from pathlib import Path

import typer

from wmrlab.cli.groups import command_group
from wmrlab.cli.output import emit, format_table, write_output
from wmrlab.errors import UsageError

app = command_group("The scenario, tuning and campaign presets shipped with wmrlab (use them as preset:NAME).")

NAME = typer.Argument(..., metavar="NAME", help="A preset's name, e.g. thesis/eight-origin-bsc_npid "
                      "(`wmrlab presets list`).")


@app.command("list")
def list_command(
    kind: str | None = typer.Option(None, "--kind", help="Only this kind: scenario, tuning, campaign, benchmark or result "
                              "(a tuning's result)."),
    as_json: bool = typer.Option(False, "--json", help="Print name, kind, title and file of each as JSON."),
    output: Path | None = typer.Option(None, "--output", "-o", help="Write the list to this file."),
) -> None:
    """Every shipped preset with its kind and title."""
    from wmrlab.scenario.presets import presets

    found = presets(kind)
    if as_json:
        emit(json.dumps([{"name": p.name, "kind": p.kind, "title": p.title, "path": str(p.path)} for p in found],
                        indent=2), output)
        return
    emit(format_table(["name", "kind", "title"], [[p.name, p.kind, p.title or ""] for p in found], align_left=3),
         output)


@app.command("show")
def show_command(name: str = NAME,
                 output: Path | None = typer.Option(None, "--output", "-o", help="Write it to this file.")) -> None:
    """Print a preset's file as written (references to other files as they are in it)."""
    from wmrlab.scenario.presets import preset_path

    emit(preset_path(name).read_text(encoding="utf-8"), output)


@app.command("copy")
def copy_command(
    name: str = NAME,
    dest: Path = typer.Argument(..., metavar="DEST", help="A file, or a directory to copy into."),
    force: bool = typer.Option(False, "--force", "-f", help="Overwrite DEST if it exists."),
) -> None:
    """Copy a preset to DEST to edit it; the references it makes to other presets keep working."""
    from wmrlab.scenario.presets import preset_path, portable_text

    source = preset_path(name)
    target = dest / source.name if dest.is_dir() else dest
    if target.exists() and not force:
        raise UsageError(f"{target}: exists; give --force to overwrite it")
    write_output(target, portable_text(source), option="DEST")
    typer.echo(f"wrote {target} (preset {name})", err=True)
