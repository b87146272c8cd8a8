"""The `wmrlab` program ends without tearing the interpreter down once numba is loaded, and only when safe:
its status, output and atexit handlers are kept; another thread or a loaded database layer mean the usual exit."""

from __future__ import annotations

import subprocess
import sys

import pytest

CHILD = """
import atexit, sys, threading
{setup}
from wmrlab.cli.process_exit import end_process

class Witness:
    def __del__(self):
        print("finalized", flush=True)  # runs when the interpreter tears the module down

witness = Witness()
atexit.register(lambda: print("atexit", flush=True))
print("output", end=" ")
end_process({code})
"""


def child(setup: str, code: str = "3") -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", CHILD.format(setup=setup, code=code)], capture_output=True,
                          text=True, timeout=120)


def test_with_numba_loaded_the_interpreter_is_not_torn_down_but_status_output_and_atexit_are_kept():
    done = child("import numba")
    assert done.returncode == 3
    assert done.stdout == "output atexit\n"  # flushed, handlers run, no finalizer


@pytest.mark.parametrize("setup", [
    "import numba\nthreading.Thread(target=threading.Event().wait, args=(2,)).start()",  # another thread
    "import numba, sqlalchemy",  # connections would close in finalizers
    "",  # numba never loaded: finalization is cheap
], ids=["thread", "database layer", "no numba"])
def test_otherwise_the_process_exits_as_usual(setup):
    done = child(setup)
    assert done.returncode == 3
    assert done.stdout == "output atexit\nfinalized\n"


@pytest.mark.parametrize("code, status, stderr", [("None", 0, ""), ("'stopped: why'", 1, "stopped: why\n")])
def test_the_code_is_read_as_sys_exit_reads_it(code, status, stderr):
    done = child("import numba", code)
    assert done.returncode == status and done.stderr == stderr and done.stdout == "output atexit\n"
