"""Command groups whose own flags are plain bool flags, so that `wmrlab COMMAND --help` stays as cheap as typer.

Newer typers (the 0.2x line) coerce every option whose value is not already a bool through a pydantic
TypeAdapter, and their own --help, --install-completion and --show-completion options default to None: a
group's options are parsed before its sub-command's, so `wmrlab tune --help` imported pydantic (about twice
typer's own start-up) only to learn that those flags were not given. Here the group's help and completion
flags default to False; typers of every version then pass them through untouched. Completion itself is typer's
(`typer.completion`), with its classes registered by `enable_completion_protocol` when a shell asks.
"""

from __future__ import annotations

import os

import typer

COMPLETE_VARIABLE = "_WMRLAB_COMPLETE"  # set by the installed completion script when the shell asks


def _show_help(ctx: typer.Context, param: typer.CallbackParam, value: bool) -> None:
    if value and not ctx.resilient_parsing:
        typer.echo(ctx.get_help())
        raise typer.Exit()


def _install_completion(ctx: typer.Context, param: typer.CallbackParam, value: bool) -> None:
    if value and not ctx.resilient_parsing:
        from typer.completion import completion_init, install_callback

        completion_init()
        install_callback(ctx, param, value)


def _show_completion(ctx: typer.Context, param: typer.CallbackParam, value: bool) -> None:
    if value and not ctx.resilient_parsing:
        from typer.completion import completion_init, show_callback

        completion_init()
        show_callback(ctx, param, value)


def help_flag():
    """`-h/--help` as a bool flag (default False) for a group that is made with `add_help_option=False`."""
    return typer.Option(False, "--help", "-h", is_eager=True, expose_value=False, callback=_show_help,
                        help="Show this message and exit.")


def install_completion_flag():
    return typer.Option(False, "--install-completion", is_eager=True, expose_value=False,
                        callback=_install_completion, help="Install completion for the current shell.")


def show_completion_flag():
    return typer.Option(False, "--show-completion", is_eager=True, expose_value=False, callback=_show_completion,
                        help="Show completion for the current shell, to copy it or customize the installation.")


def command_group(help: str) -> typer.Typer:
    """A sub-command group (`wmrlab export …`) with the plain help flag; no arguments print its help."""
    group = typer.Typer(help=help, no_args_is_help=True, rich_markup_mode=None, add_completion=False,
                        add_help_option=False)

    @group.callback()
    def _flags(show_help: bool = help_flag()) -> None:
        pass

    return group


def enable_completion_protocol() -> None:
    """Register typer's completion classes when the shell's completion script calls the command (typer does
    so only for apps that let it add its own completion options)."""
    if os.environ.get(COMPLETE_VARIABLE):
        from typer.completion import completion_init

        completion_init()
