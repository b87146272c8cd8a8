"""Ending the `wmrlab` process once a command is done, without tearing the interpreter down when that is safe.

A process that has loaded numba's compiled code spends about 0.4 s of CPU (seconds of wall time on a loaded
machine) in interpreter finalization, freeing numba's typing and lowering registries and its LLVM objects one
by one — after the command's work is done and its output written, and for nothing the user sees. `end_process`
skips that finalization: it flushes stdout and stderr, runs the `atexit` handlers (logging's flush, temporary
files' cleanup, multiprocessing's) and leaves with `os._exit`. It does so only when nothing else could still
need the interpreter: no other Python thread alive and no database layer loaded (whose connections close in
finalizers); otherwise, and when numba was never loaded, the process exits as usual.
"""

from __future__ import annotations

import atexit
import os
import sys
import threading
from typing import NoReturn

_COSTLY_TEARDOWN = "numba"  # loaded: finalization costs more than the rest of a short command
_FINALIZED_STATE = ("sqlalchemy",)  # loaded: open connections close in finalizers; let them


def end_process(code: object) -> NoReturn:
    """Exit with `code`, read as `sys.exit` reads it (None: 0; an int; anything else: printed, then 1)."""
    if not _may_skip_finalization():
        sys.exit(code)
    if code is None:
        status = 0
    elif isinstance(code, int):
        status = code
    else:
        print(code, file=sys.stderr)
        status = 1
    if not _flushed():  # a closed or broken pipe: let the usual exit report it
        sys.exit(status)
    atexit._run_exitfuncs()
    _flushed()  # what the handlers wrote
    os._exit(status)


def _flushed() -> bool:
    try:
        sys.stdout.flush()
        sys.stderr.flush()
    except (OSError, ValueError):
        return False
    return True


def _may_skip_finalization() -> bool:
    return (_COSTLY_TEARDOWN in sys.modules and threading.active_count() == 1
            and not any(name in sys.modules for name in _FINALIZED_STATE))
