"""The benchmark's cell pool: its processes die with the process that started them, however it ends."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time

from tests.processes import alive, children

# starts a pool of two warm processes, prints their ids and waits; killed with SIGKILL, it runs no shutdown code
STARTER = """
import sys
from wmrlab.benchmark.pool import CellPool
pool = CellPool(2)
pool.warm()
print(" ".join(str(pid) for pid in pool._executor._processes), flush=True)
sys.stdin.read()
"""


def test_a_process_killed_with_sigkill_leaves_none_of_its_cell_pool_behind():
    starter = subprocess.Popen([sys.executable, "-c", STARTER], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                               text=True)
    try:
        pool = [int(pid) for pid in starter.stdout.readline().split()]
        helpers = children(starter.pid)  # the forkserver and the resource tracker
        assert len(pool) == 2 and all(alive(p) for p in pool)
        os.kill(starter.pid, signal.SIGKILL)
        starter.wait(timeout=10)
        deadline = time.monotonic() + 15
        while any(alive(p) for p in pool + helpers) and time.monotonic() < deadline:
            time.sleep(0.1)
        assert [p for p in pool + helpers if alive(p)] == []
    finally:
        starter.kill()
        for pid in pool + helpers:
            if alive(pid):
                os.kill(pid, signal.SIGKILL)
