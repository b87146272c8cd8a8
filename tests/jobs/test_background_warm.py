"""The background warmer compiles at the scheduler's idle class and goes when told, whatever it is doing."""

from __future__ import annotations

import os
import time

from tests.processes import alive
from wmrlab.jobs.background_warm import BackgroundWarmer


def test_the_warmer_runs_at_idle_priority_and_is_killed_by_stop():
    warmer = BackgroundWarmer()
    warmer.start()
    try:
        pid = warmer.pid
        deadline = time.monotonic() + 60
        while os.sched_getscheduler(pid) != os.SCHED_IDLE:  # set first thing in the spawned interpreter
            assert time.monotonic() < deadline and alive(pid), "never at idle priority"
            time.sleep(0.02)
    finally:
        warmer.stop()
    assert not alive(pid)


def test_a_warmer_left_by_its_parent_exits_by_itself(tmp_path):
    """Killed with SIGKILL, the service runs no shutdown: its warmer sees itself orphaned and ends."""
    import subprocess
    import sys

    script = ("import sys, time\n"
              "from wmrlab.jobs.background_warm import BackgroundWarmer\n"
              "if __name__ == '__main__':\n"
              "    w = BackgroundWarmer(); w.start(); print(w.pid, flush=True); time.sleep(600)\n")
    (tmp_path / "parent.py").write_text(script)
    parent = subprocess.Popen([sys.executable, str(tmp_path / "parent.py")], stdout=subprocess.PIPE, text=True)
    pid = int(parent.stdout.readline())
    parent.kill()
    parent.wait()
    deadline = time.monotonic() + 30
    while alive(pid):
        assert time.monotonic() < deadline, "the orphaned warmer is still running"
        time.sleep(0.05)
