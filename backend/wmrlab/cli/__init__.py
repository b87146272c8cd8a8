"""The `wmrlab` command line."""


def first_command(args: list[str]) -> str | None:
    """The command a command line names: its first argument that is not an option."""
    return next((arg for arg in args if not arg.startswith("-")), None)
