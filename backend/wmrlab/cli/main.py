"""Entry point of the `wmrlab` command: wires the sub-commands together and turns errors into one line.

Start-up stays cheap: a command line that names a command imports that command's module alone, the command
modules import only typer at load time, and the numerics, the database and the web stack are imported inside
the commands that need them, so `wmrlab --help` and `wmrlab COMMAND --help` never load numba or scipy. Exit codes: 0 done, 2 a usage error (a flag, a file, a document, an id that is wrong), 1 a
failure while running (a database missing or behind, a server that does not answer, a file not written). With
`--json` an error is one JSON object on stderr instead of an `error: …` line.
"""

from __future__ import annotations

import json
import os
import sys
from functools import cache
from importlib import import_module

import typer

from wmrlab import __version__
from wmrlab.cli import first_command
from wmrlab.cli.groups import (COMPLETE_VARIABLE, enable_completion_protocol, help_flag, install_completion_flag,
                               show_completion_flag)
from wmrlab.cli.process_exit import end_process
from wmrlab.errors import UsageError, WmrlabError

# (name, module under wmrlab.cli, function) of each command, then (name, module whose `app` it is) of each
# group, in the order of `wmrlab --help`
COMMANDS = (("simulate", "simulate", "simulate_command"), ("reproduce", "reproduce", "reproduce_command"),
            ("bench", "bench", "bench_command"), ("tune", "tune", "tune_command"),
            ("campaign", "campaign", "campaign_command"), ("robots", "robots", "robots_command"),
            ("benchmark", "benchmark", "benchmark_command"), ("controllers", "controllers", "controllers_command"),
            ("serve", "serve", "serve_command"), ("worker", "worker", "worker_command"),
            ("identify", "identify", "identify_command"), ("replay", "identify", "replay_command"),
            ("bound", "bound", "bound_command"))
GROUPS = (("export", "export"), ("presets", "presets"), ("db", "db"), ("token", "token"), ("log", "log"))


def _print_version(value: bool) -> None:
    if value:
        typer.echo(f"wmrlab {__version__}")
        raise typer.Exit()


def _root(version: bool = typer.Option(False, "--version", "-V", callback=_print_version, is_eager=True,
                                       help="Print the version and exit."),
          install_completion: bool = install_completion_flag(), show_completion: bool = show_completion_flag(),
          show_help: bool = help_flag()) -> None:
    """Simulate, GA-tune and compare trajectory-tracking controllers for two-wheeled mobile robots."""


def build_app(only: str | None = None) -> typer.Typer:
    """The `wmrlab` app with every command, or with only the command or group named `only`: a command line
    that names one imports that command's module and no other."""
    root = typer.Typer(
        name="wmrlab",
        help="Simulate, GA-tune and compare trajectory-tracking controllers for two-wheeled mobile robots.\n\n"
             "Every command is a fresh process (about a second of numba start-up before it simulates); for loops "
             "over many runs use the Python API (`import wmrlab`: wmrlab.simulate, wmrlab.tune) or the service "
             "(`wmrlab serve`, whose workers stay warm), or give `wmrlab simulate` several files.",
        no_args_is_help=True,
        pretty_exceptions_enable=False,
        rich_markup_mode=None,  # usage errors as plain lines, not boxes
        context_settings={"help_option_names": ["-h", "--help"]},
        add_completion=False,  # typer's own help and completion options cost a pydantic import: see cli.groups
        add_help_option=False,
    )
    root.callback()(_root)
    for name, module, function in COMMANDS:
        if only in (None, name):
            root.command(name)(getattr(import_module(f"wmrlab.cli.{module}"), function))
    for name, module in GROUPS:
        if only in (None, name):
            root.add_typer(import_module(f"wmrlab.cli.{module}").app, name=name)
    return root


@cache
def _full_app() -> typer.Typer:
    return build_app()


def __getattr__(name: str):
    """`app`, the app with every command (for CliRunner and `command_paths`), built on first use."""
    if name == "app":
        return _full_app()
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def _app_for(args: list[str]) -> typer.Typer:
    """The app holding only the command the line names first, else every command (the root's help, an unknown
    name, the shell asking for completions)."""
    first = first_command(args)
    known = {c[0] for c in COMMANDS} | {g[0] for g in GROUPS}
    if first in known and not os.environ.get(COMPLETE_VARIABLE):
        return build_app(only=first)
    return _full_app()


def command_paths() -> list[tuple[str, ...]]:
    """Every command of `wmrlab`: () for the root, then each command and group, and each group's commands."""
    def walk(command, path):
        yield path
        for name, sub in getattr(command, "commands", {}).items():
            yield from walk(sub, (*path, name))

    return list(walk(typer.main.get_command(_full_app()), ()))


USAGE, FAILURE = 2, 1
# click's exceptions, or those of the click that newer typers carry inside them
_ClickUsageError, _ClickException = typer.BadParameter.__mro__[1:3]


def main(argv: list[str] | None = None) -> None:
    """Run the command line in `argv` (default: sys.argv) and exit with 0, 1 or 2."""
    args = sys.argv[1:] if argv is None else argv
    as_json = "--json" in args
    enable_completion_protocol()
    try:
        command = typer.main.get_command(_app_for(args))
        code = command.main(args=args, prog_name="wmrlab", standalone_mode=False)
    except _ClickUsageError as exc:  # a flag or argument click itself refuses
        if as_json:
            _json_error("usage", exc.format_message())
        else:
            exc.show()
        sys.exit(USAGE)
    except _ClickException as exc:
        if as_json:
            _json_error("failure", exc.format_message())
        else:
            exc.show()
        sys.exit(exc.exit_code)
    except typer.Abort:
        typer.echo("aborted", err=True)
        sys.exit(FAILURE)
    except WmrlabError as exc:
        usage = isinstance(exc, UsageError)
        _error("usage" if usage else "failure", str(exc), as_json, errors=getattr(exc, "errors", None),
               field=getattr(exc, "field", None))
        sys.exit(USAGE if usage else FAILURE)
    except Exception as exc:
        from pydantic import ValidationError

        if not isinstance(exc, ValidationError):
            raise
        from wmrlab.scenario.errors import describe_errors

        # settings from the environment (WMRLAB_*)
        entries = describe_errors(exc, prefix="settings")
        if as_json:
            _json_error("usage", "invalid settings", errors=entries)
        else:
            for entry in entries:
                typer.echo(f"error: {entry['field']}: got {entry.get('value')!r}; {entry['message']}", err=True)
        sys.exit(USAGE)
    sys.exit(code if isinstance(code, int) else 0)


def _error(kind: str, message: str, as_json: bool, **extra) -> None:
    if as_json:
        _json_error(kind, message, **extra)
    else:
        typer.echo(f"error: {message}", err=True)


def _json_error(kind: str, message: str, **extra) -> None:
    """{"error": {"kind": "usage" | "failure", "message": …, "field"?: …, "errors"?: [{field, value, message}]}}"""
    body = {"kind": kind, "message": message} | {k: v for k, v in extra.items() if v is not None}
    typer.echo(json.dumps({"error": body}, default=str), err=True)


def run() -> None:
    """The `wmrlab` program (the console script, and `python -m wmrlab.cli.main`): `main()`, then the process
    ends, without tearing the interpreter down where that is safe (`process_exit`)."""
    try:
        main()
    except SystemExit as done:
        end_process(done.code)


if __name__ == "__main__":
    run()
