"""The `wmrlab` console script: a numerical command goes to this environment's `wmrlab daemon` if one runs
(`wmrlab.cli.warm.client`), and every other command line runs here (`wmrlab.cli.main.run`). Deciding costs
the standard library alone, so a command that runs here starts as it would without a daemon."""

from __future__ import annotations

import sys


def run() -> None:
    from wmrlab.cli import first_command
    from wmrlab.cli.warm import HANDED_OFF

    if first_command(sys.argv[1:]) in HANDED_OFF:
        from wmrlab.cli.warm.client import hand_off

        status = hand_off(sys.argv[1:])
        if status is not None:
            sys.stdout.flush()
            raise SystemExit(status)
    from wmrlab.cli.main import run as run_here

    run_here()


if __name__ == "__main__":
    run()
