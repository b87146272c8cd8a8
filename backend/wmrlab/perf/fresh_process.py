"""Timing commands in fresh interpreters: wall and CPU time of each child, rounds interleaved so that a burst of
the machine's other load falls on every command alike, the best round kept.

Bytecode is cached as in an installed package (pip compiles it at install) or a checkout that Python may write
`__pycache__` into. An environment that sets PYTHONDONTWRITEBYTECODE would have every child compile wmrlab's
sources anew (third-party packages keep their installed bytecode), which no user pays; the children then read
and write their bytecode under a private PYTHONPYCACHEPREFIX instead, warmed by one untimed round.
"""

from __future__ import annotations

import os
import subprocess
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

_NO_BYTECODE = "PYTHONDONTWRITEBYTECODE"


@dataclass(frozen=True)
class Timing:
    """The best wall time of a command over the rounds, and the CPU time (user + system) of that round."""

    wall: float
    cpu: float


def child_environment(cache_root: Path) -> tuple[dict[str, str], str]:
    """The children's environment and a note on how their bytecode is cached."""
    env = dict(os.environ)
    if not env.get(_NO_BYTECODE):
        return env, "bytecode cached as Python does by default"
    del env[_NO_BYTECODE]
    prefix = cache_root / "bytecode"
    env["PYTHONPYCACHEPREFIX"] = str(prefix)
    return env, f"bytecode cached in {prefix} ({_NO_BYTECODE} is set here)"


def run_timed(command: Sequence[str], env: dict[str, str]) -> Timing:
    """One run of `command`; a failing command raises CalledProcessError with its stderr."""
    start = time.perf_counter()
    child = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=env)
    stderr = child.stderr.read()
    _, status, usage = os.wait4(child.pid, 0)
    wall = time.perf_counter() - start
    child.returncode = os.waitstatus_to_exitcode(status)
    child.stderr.close()
    if child.returncode:
        raise subprocess.CalledProcessError(child.returncode, list(command), stderr=stderr.decode(errors="replace"))
    return Timing(wall, usage.ru_utime + usage.ru_stime)


def best_of_rounds(work: dict[str, Callable[[], Timing]], rounds: int) -> dict[str, Timing]:
    """Run every item of `work` once per round, in order, after one untimed round; keep each item's best."""
    for measure in work.values():
        measure()
    best: dict[str, Timing] = {}
    for _ in range(rounds):
        for key, measure in work.items():
            timing = measure()
            if key not in best or timing.wall < best[key].wall:
                best[key] = timing
    return best
