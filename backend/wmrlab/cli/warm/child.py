"""The daemon's forked child: take over the command's context, then run it as the `wmrlab` program does.

The child takes the command's standard streams (the descriptors it sent) with their encodings and buffering,
its working directory, environment, umask and arguments; it gets the signal dispositions of a fresh
interpreter, fresh random states and a session of its own, and is killed if the daemon is. Then
`wmrlab.cli.main.run` runs the command, and the child ends as that program ends (`process_exit`), so its exit
status is the command's.
"""

from __future__ import annotations

import io
import os
import random
import signal
import sys

from wmrlab.cli.warm.request import Request
from wmrlab.parent_death import die_with_parent


def run_command(request: Request) -> None:
    """Run the request's command in this process; returns only through SystemExit (or os._exit)."""
    _take_streams(request)
    os.chdir(request.cwd)
    os.environ.clear()
    os.environ.update(request.environ)
    os.umask(request.umask)
    os.setsid()  # signals for the daemon's group are not the command's
    die_with_parent()  # a daemon killed outright leaves no command running unseen
    signal.signal(signal.SIGINT, signal.default_int_handler)
    for signum in (signal.SIGTERM, signal.SIGHUP, signal.SIGCHLD, signal.SIGUSR1, signal.SIGUSR2):
        signal.signal(signum, signal.SIG_DFL)
    for signum in request.ignored_signals:  # as the command's own process ignores them
        signal.signal(signum, signal.SIG_IGN)
    random.seed()
    if "numpy" in sys.modules:
        sys.modules["numpy"].random.seed()  # the legacy global state, otherwise every child's would be equal
    sys.argv = ["wmrlab", *request.argv]
    from wmrlab.cli.main import run

    run()


def _take_streams(request: Request) -> None:
    for target, descriptor in enumerate(request.descriptors):
        os.dup2(descriptor, target)
        os.close(descriptor)
    modes = ("r", "w", "w")
    streams = []
    for descriptor, (mode, settings) in enumerate(zip(modes, request.streams)):
        raw = io.FileIO(descriptor, mode, closefd=False)
        buffered = io.BufferedReader(raw) if mode == "r" else io.BufferedWriter(raw)
        streams.append(io.TextIOWrapper(buffered, encoding=settings["encoding"], errors=settings["errors"],
                                        line_buffering=bool(settings.get("line_buffering")),
                                        write_through=bool(settings.get("write_through"))))
    sys.stdin, sys.stdout, sys.stderr = streams
    sys.__stdin__, sys.__stdout__, sys.__stderr__ = streams
