"""The command's side of a daemon: hand this command line to a running `wmrlab daemon` of the same
environment, forward the signals it receives, and end as the daemon's child ended.

Nothing is handed off unless a daemon of this environment's key answers (`address`) and the command is one
of `HANDED_OFF` without `--help`; otherwise `hand_off` returns None before the command has started anywhere,
and the command runs in this process. Once the daemon has forked the child, the child is the command: its
exit status, or the signal that ended it, becomes this process's.
"""

from __future__ import annotations

import os
import signal
import socket
import sys

from wmrlab.cli import first_command
from wmrlab.cli.warm import HANDED_OFF, address, protocol

_HELP = ("--help", "-h")


def hand_off(args: list[str]) -> int | None:
    """Run `args` in this environment's daemon and return its exit status; None if no daemon runs it."""
    if not _may_hand_off(args):
        return None
    connection = _connect()
    if connection is None:
        return None
    with connection:
        try:
            request = _request(args)
        except OSError:  # no working directory left: let the command report it in this process
            return None
        try:
            protocol.send(connection, {"run": request}, [0, 1, 2])
            started, _ = protocol.receive(connection)
        except OSError:
            return None  # the daemon went away before it started anything: run here
        if not started or "pid" not in started:
            return None
        return _follow(connection)


def _may_hand_off(args: list[str]) -> bool:
    if first_command(args) not in HANDED_OFF or any(arg in _HELP for arg in args):
        return False
    if os.environ.get(address.DISABLE_VARIABLE):
        return False
    if any(name.startswith("_") and name.endswith("_COMPLETE") for name in os.environ):  # shell completion
        return False
    try:
        for descriptor in (0, 1, 2):
            os.fstat(descriptor)
    except OSError:  # a closed standard stream: nothing to hand over
        return False
    return True


def _connect() -> socket.socket | None:
    try:
        _, _, path = address.this_environment()
    except (address.RuntimeDirectoryError, ValueError):
        return None
    connection = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    try:
        connection.connect(os.fspath(path))
    except OSError:  # none, or one that has died: its socket is refused
        connection.close()
        return None
    return connection


def _request(args: list[str]) -> dict:
    mask = os.umask(0)
    os.umask(mask)
    streams = [{"encoding": stream.encoding, "errors": stream.errors,
                "line_buffering": stream.line_buffering, "write_through": getattr(stream, "write_through", False)}
               for stream in (sys.stdin, sys.stdout, sys.stderr)]
    ignored = [int(signum) for signum in protocol.FORWARDED_SIGNALS if signal.getsignal(signum) == signal.SIG_IGN]
    return {"argv": args, "cwd": os.getcwd(), "environ": dict(os.environ), "umask": mask, "streams": streams,
            "ignored_signals": ignored}


def _follow(connection: socket.socket) -> int:
    """Forward signals until the daemon reports how the child ended; then end the same way."""
    def forward(signum, _frame):
        try:
            protocol.send(connection, {"signal": signum})
        except OSError:
            pass

    # what this process ignores (a background job's SIGINT, nohup's SIGHUP) its child ignores too
    previous = {signum: signal.signal(signum, forward) for signum in protocol.FORWARDED_SIGNALS
                if signal.getsignal(signum) != signal.SIG_IGN}
    try:
        while True:
            message, _ = protocol.receive(connection)
            if message is None:
                print("error: the wmrlab daemon went away while it ran this command", file=sys.stderr)
                return 1
            if "exit" in message:
                return int(message["exit"])
            if "killed" in message:
                return _die_of(int(message["killed"]))
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)


# signals whose default action dumps core: this process exits with 128 + signal instead of dumping its own
_DUMPING = frozenset({signal.SIGQUIT, signal.SIGILL, signal.SIGABRT, signal.SIGFPE, signal.SIGSEGV, signal.SIGBUS,
                      signal.SIGSYS, signal.SIGTRAP, signal.SIGXCPU, signal.SIGXFSZ})


def _die_of(signum: int) -> int:
    """End of the signal that ended the child, as a shell reports it; 128 + signal if it is not fatal here
    or would dump this process's core."""
    sys.stdout.flush()
    if signum in _DUMPING:
        print(f"wmrlab: the command's process died of {signal.Signals(signum).name}", file=sys.stderr)
        return 128 + signum
    signal.signal(signum, signal.SIG_DFL)
    os.kill(os.getpid(), signum)
    return 128 + signum


def ask(path: os.PathLike | str, message: dict, timeout: float = 10.0) -> dict | None:
    """A control message (`{"status": true}`, `{"stop": true}`) to the daemon on `path`: its answer, or None
    if nothing answers there."""
    try:
        with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as connection:
            connection.settimeout(timeout)
            connection.connect(os.fspath(path))
            protocol.send(connection, message)
            answer, _ = protocol.receive(connection)
            return answer
    except OSError:
        return None
