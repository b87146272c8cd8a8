"""The real `wmrlab` entry point run in a Python process of its own, for tests of its exit status and of exactly
what it writes to stdout and stderr: one interpreter start for a whole list of command lines."""

from __future__ import annotations

import json
import subprocess
import sys
from typing import NamedTuple

_EACH_IN_ONE_PROCESS = """
import contextlib, io, json, sys
from wmrlab.cli.main import main
answers = []
for args in json.loads(sys.stdin.read()):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            main(args)
            code = 0
        except SystemExit as exit:
            code = exit.code
    answers.append([code, out.getvalue(), err.getvalue()])
print(json.dumps(answers))
"""


class Exited(NamedTuple):
    returncode: int
    stdout: str
    stderr: str


def run_each(*command_lines: list[str], timeout: float = 120) -> list[Exited]:
    """How `wmrlab ARGS…` exited, and what it wrote, for each command line in turn (in one process)."""
    done = subprocess.run([sys.executable, "-c", _EACH_IN_ONE_PROCESS], capture_output=True, text=True,
                          input=json.dumps([list(args) for args in command_lines]), timeout=timeout)
    assert done.returncode == 0, done.stderr
    return [Exited(*answer) for answer in json.loads(done.stdout.splitlines()[-1])]


def run(*args: str) -> Exited:
    """How `wmrlab ARGS…` exited, and what it wrote."""
    return run_each(list(args))[0]
