"""`wmrlab daemon`: a warm process that `simulate`, `reproduce`, `tune`, `campaign` and `benchmark` hand
themselves to, so that a command line pays for its own work and not for loading numba and the compiled loops
again (`wmrlab.cli.warm`).

A daemon serves the commands of the environment it was started in (the same interpreter, packages, wmrlab
sources and numba settings); a command from any other environment, or any command while none runs, runs in
its own process as usual. `WMRLAB_NO_DAEMON=1` keeps a command in its own process.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import typer

from wmrlab.cli.groups import command_group
from wmrlab.cli.output import print_json
from wmrlab.errors import UsageError, WmrlabError

app = command_group("A warm process that numerical commands hand themselves to: start, stop, status, run.")

_IDLE_HELP = "Stop after this many seconds without a command (0: never)."
_PROGRAM = ("import sys\nfrom wmrlab.cli.warm.server import main\n"
            "main(float(sys.argv[1]), tuple(sys.argv[2:]) or None)\n")


def _this_environment() -> tuple[Path, str, Path]:
    from wmrlab.cli.warm import address

    try:
        return address.this_environment(create=True)
    except (address.RuntimeDirectoryError, ValueError) as exc:
        raise UsageError(f"{address.RUNTIME_VARIABLE}: {exc}") from None


def _status(path: Path) -> dict | None:
    from wmrlab.cli.warm.client import ask

    answer = ask(path, {"status": True})
    return None if answer is None else answer.get("status")


def _check_controllers(names: list[str]) -> tuple[str, ...]:
    from wmrlab.core import controllers

    known = controllers.names()
    for name in names:
        if name not in known:
            raise UsageError(f"--controller: got {name!r}; allowed: {', '.join(known)}")
    return tuple(names)


def _idle(value: float) -> float:
    if not value >= 0:
        raise UsageError(f"--idle-timeout: got {value!r}; allowed: seconds >= 0 (0: never)")
    return value


@app.command("start")
def start_command(
    idle_timeout: float = typer.Option(1800.0, "--idle-timeout", metavar="SECONDS", help=_IDLE_HELP),
    controller: list[str] = typer.Option([], "--controller", metavar="NAME", help="Warm only this controller's "
                                         "compiled loops (repeatable; default: every registered controller)."),
    wait: float = typer.Option(600.0, "--wait", metavar="SECONDS", help="Seconds to wait for the daemon to be ready (it compiles "
                               "loops missing from the cache first)."),
) -> None:
    """Start this environment's daemon in the background, and return once it serves commands."""
    names, idle_timeout = _check_controllers(controller), _idle(idle_timeout)
    _, _, path = _this_environment()
    running = _status(path)
    if running is not None:
        typer.echo(f"wmrlab daemon already running (pid {running['pid']}) on {path}")
        return
    log = path.with_suffix(".log")
    with open(log, "ab") as output:
        process = subprocess.Popen([sys.executable, "-c", _PROGRAM, repr(idle_timeout), *names],
                                   stdin=subprocess.DEVNULL, stdout=output, stderr=output, start_new_session=True,
                                   cwd="/")
    deadline = time.monotonic() + wait
    while (status := _status(path)) is None or status["pid"] != process.pid:
        if process.poll() is not None:
            if status is not None:  # another start won the socket meanwhile
                typer.echo(f"wmrlab daemon already running (pid {status['pid']}) on {path}")
                return
            raise WmrlabError(f"the wmrlab daemon exited with status {process.returncode} before it served; "
                              f"its log: {log}\n{_tail(log)}")
        if time.monotonic() > deadline:
            raise WmrlabError(f"the wmrlab daemon (pid {process.pid}) is not ready after {wait:g} s; it goes on "
                              f"warming in the background; its log: {log}")
        time.sleep(0.05)
    typer.echo(f"wmrlab daemon (pid {process.pid}) serving on {path}; log {log}")


@app.command("run")
def run_command(
    idle_timeout: float = typer.Option(0.0, "--idle-timeout", metavar="SECONDS", help=_IDLE_HELP),
    controller: list[str] = typer.Option([], "--controller", metavar="NAME",
                                         help="Warm only this controller (repeatable)."),
) -> None:
    """Run this environment's daemon in the foreground (logging to stderr) until stopped or interrupted."""
    from wmrlab.cli.warm.server import main

    names, idle_timeout = _check_controllers(controller), _idle(idle_timeout)
    _, _, path = _this_environment()
    if _status(path) is not None:
        raise WmrlabError(f"a wmrlab daemon already serves on {path}; `wmrlab daemon stop` first")
    main(idle_timeout, names or None)


@app.command("stop")
def stop_command(
    every: bool = typer.Option(False, "--all", help="Stop the daemons of every environment, not only this one's."),
    wait: float = typer.Option(60.0, "--wait", metavar="SECONDS", help="Seconds to wait for running commands to end."),
) -> None:
    """Stop the daemon: it takes no new command, and ends once those it runs have ended."""
    from wmrlab.cli.warm.client import ask

    directory, _, path = _this_environment()
    paths = sorted(directory.glob("daemon-*.sock")) if every else [path]
    stopped = 0
    for socket_path in paths:
        status = _status(socket_path)
        if status is None or ask(socket_path, {"stop": True}) is None:
            continue
        _wait_gone(status["pid"], wait)
        typer.echo(f"stopped the wmrlab daemon (pid {status['pid']}) on {socket_path}")
        stopped += 1
    if not stopped:
        typer.echo("no wmrlab daemon was running" + ("" if every else " for this environment"))


@app.command("status")
def status_command(as_json: bool = typer.Option(False, "--json", help="Print the status as JSON.")) -> None:
    """Whether this environment's daemon runs, what it has served, and the daemons of other environments.
    Exit status 0 if this environment's daemon runs, 1 otherwise."""
    directory, key, path = _this_environment()
    mine = _status(path)
    others = [status for other in sorted(directory.glob("daemon-*.sock")) if other != path
              and (status := _status(other)) is not None]
    if as_json:
        print_json({"running": mine is not None, "socket": os.fspath(path), "key": key, "daemon": mine,
                    "other_environments": others})
    elif mine is None:
        typer.echo(f"no wmrlab daemon for this environment (it would serve on {path})")
    else:
        started = time.strftime("%Y-%m-%d %H:%M:%S", time.localtime(mine["started"]))
        idle = "never" if not mine["idle_timeout"] else f"after {mine['idle_timeout']:g} s idle"
        typer.echo(f"wmrlab daemon (pid {mine['pid']}) serving on {path} since {started}: {mine['served']} "
                   f"commands served, {mine['running']} running; stops {idle}")
    if not as_json:
        for other in others:
            typer.echo(f"another environment's daemon (pid {other['pid']}) on {other['socket']}")
    if mine is None:
        raise typer.Exit(1)


def _wait_gone(pid: int, wait: float) -> None:
    deadline = time.monotonic() + wait
    while time.monotonic() < deadline:
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            return
        time.sleep(0.05)
    raise WmrlabError(f"the wmrlab daemon (pid {pid}) still runs after {wait:g} s: it waits for the commands it "
                      f"runs to end")


def _tail(log: Path, lines: int = 20) -> str:
    try:
        return "\n".join(log.read_text(errors="replace").splitlines()[-lines:])
    except OSError:
        return ""

