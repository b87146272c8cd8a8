"""Processes that die with the process that started them: Linux's parent-death signal (prctl PR_SET_PDEATHSIG).

A parent killed with SIGKILL runs no shutdown code, so the pools it started (the service's jobs, the benchmark's
cells) must end by themselves: a pool process idle on its call queue, or the forkserver that forked it, would
otherwise wait there for ever. `pool_context` gives the start method for such a pool: with forkserver, this
module is the forkserver's first preload and arms the signal there (in the forkserver, a direct child of the
process that named itself in PARENT_VARIABLE; imported anywhere else it does nothing), and each pool process calls
`die_with_parent` as it starts, so the forkserver goes with its parent and every pool process with the
forkserver; the resource tracker then reads the end of its pipe and exits.

The signal fires when the parent *thread* ends, so a pool started from a short-lived thread (a request's
worker thread in the service) cannot use it: its processes call `exit_when_orphaned` instead, a watchdog thread
that ends the process once it has been re-parented.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import multiprocessing
import os
import signal
import sys
import threading
import time

PARENT_VARIABLE = "WMRLAB_POOL_PARENT"
_PR_SET_PDEATHSIG = 1  # <linux/prctl.h>


def die_with_parent() -> None:
    """Have the kernel SIGKILL this process when its parent exits (Linux only; elsewhere nothing happens)."""
    parent = os.getppid()
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c"), use_errno=True)
        if libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0) != 0:
            return
    except (OSError, AttributeError, TypeError):
        return
    if os.getppid() != parent:  # the parent was gone before the signal was armed
        os._exit(1)


def exit_when_orphaned(parent: int, interval: float = 0.5) -> None:
    """Start a daemon thread that ends this process (os._exit) once its parent is no longer `parent`: the
    parent died and the process was re-parented. A pool initializer; `parent` is the starter's os.getpid()."""

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(interval)
        os._exit(1)

    threading.Thread(target=watch, name="exit-when-orphaned", daemon=True).start()


def pool_context(preload: list[str]):
    """A multiprocessing context for a pool whose processes call `die_with_parent`: forkserver (children never
    inherit this process's threads or sockets), with this module and then `preload` loaded in the forkserver;
    spawn where there is no forkserver. The forkserver is one per process: when it already runs, it is armed."""
    if "forkserver" not in multiprocessing.get_all_start_methods():
        return multiprocessing.get_context("spawn")
    context = multiprocessing.get_context("forkserver")
    os.environ[PARENT_VARIABLE] = str(os.getpid())
    context.set_forkserver_preload([__name__, *preload])
    return context


def _is_forkserver() -> bool:
    """Whether this process is a multiprocessing forkserver: its command line runs the forkserver's main. A
    process the pool's parent spawned otherwise (a background worker, from a request's thread) is its direct
    child too, with the same environment, but must not die with the thread that started it."""
    return any("multiprocessing.forkserver import main" in arg for arg in sys.orig_argv)


if os.environ.get(PARENT_VARIABLE) == str(os.getppid()) and _is_forkserver():  # started by the pool's parent
    die_with_parent()
