"""A job's wait for compiled loops, said on the job while it lasts.

numba compiles a controller's loop on its first call in a process, unless its on-disk cache has it already
(then it loads in a fraction of a second and nothing is said). For the first run on a machine that takes
seconds per loop, so the outermost compile of a generated loop module (`wmrlab.core.specialise`) records a
`compiling` event on the job ("compiling the BSC+NPID loop, first run on this machine") and a `compiled` event
with its seconds when it ends; `GET /api/jobs/{id}` and the job's event stream carry them.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from datetime import datetime, timezone
from typing import Any

log = logging.getLogger("wmrlab.jobs")

GENERATED_PREFIX = "wmrlab_kernel_"  # module names of specialise's generated loop modules
_VARIANTS = {"run": "loop", "run_batch": "batch loop", "run_ensemble": "ensemble loop",
             "run_realistic": "realistic loop", "run_realistic_batch": "realistic batch loop"}

Note = Callable[[str, dict[str, Any]], None]


def loop_label(function) -> str | None:
    """'the BSC+NPID loop' for an entry point of a generated loop module; None for any other compiled function."""
    module = getattr(function, "__module__", "") or ""
    if not module.startswith(GENERATED_PREFIX):
        return None
    name = module[len(GENERATED_PREFIX):].rsplit("_", 1)[0]
    try:
        from wmrlab.core import controllers

        label = controllers.get(name).label
    except Exception:  # a controller unregistered meanwhile: its name will do
        label = name
    return f"the {label} {_VARIANTS.get(function.__name__, function.__name__)}"


class CompileWatch:
    """A numba compile-event listener calling `note(event, data)` at the start and end of each outermost
    compile of a generated loop. A note that fails is logged, never raised into the compiler."""

    def __init__(self, note: Note):
        from numba.core import event

        class Listener(event.Listener):
            def on_start(listener, ev) -> None:
                self._start(ev.data["dispatcher"])

            def on_end(listener, ev) -> None:
                self._end()

        self.listener = Listener()
        self._note = note
        self._depth = 0
        self._open: tuple[str, float] | None = None

    def _start(self, dispatcher) -> None:
        self._depth += 1
        if self._depth != 1:
            return
        label = loop_label(getattr(dispatcher, "py_func", None))
        if label is None:
            return
        self._open = label, time.monotonic()
        self._send("compiling", {"loop": label, "message": f"compiling {label}, first run on this machine",
                                 "since": datetime.now(timezone.utc).isoformat()})

    def _end(self) -> None:
        self._depth = max(0, self._depth - 1)
        if self._depth or self._open is None:
            return
        label, started = self._open
        self._open = None
        self._send("compiled", {"loop": label, "seconds": round(time.monotonic() - started, 3)})

    def _send(self, event: str, data: dict[str, Any]) -> None:
        try:
            self._note(event, data)
        except Exception as exc:  # the job finds a lost lease at its next report
            log.debug("could not record %s: %s", event, exc)


@contextmanager
def watching_compiles(note: Note) -> Iterator[CompileWatch]:
    """Within the block, compiles of generated loops in this thread are noted through `note`."""
    from numba.core import event

    watch = CompileWatch(note)
    with event.install_listener("numba:compile", watch.listener):
        yield watch
