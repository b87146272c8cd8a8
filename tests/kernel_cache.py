"""Every controller's compiled loops put into the kernel cache once per test run, before pytest-xdist starts its
workers: the controllers are shared out among as many fresh processes as there will be workers, each compiling
(or loading) the loops of its share. The workers' session fixture then only loads them from the cache, instead
of every worker compiling the same loops at the same time.

`WMRLAB_TEST_CONTROLLERS` (names separated by spaces or commas) narrows the warm-up to the controllers a subset
of the tests simulates (the lowest-versions step's); any other compiles on its first call as in a job.

The cache is the one `wmrlab.core.specialise.kernel_directory` names (`.ci/run` sets `WMRLAB_KERNEL_DIR` and
`NUMBA_CACHE_DIR` to a directory of the run's own); tests that need a cold cache set their own empty ones.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
import time

_WARM = "import sys; from wmrlab.core.specialise import warm_kernels; warm_kernels(tuple(sys.argv[1:]))"


def warmed_controllers() -> tuple[str, ...]:
    """The controllers whose loops the run warms: `WMRLAB_TEST_CONTROLLERS`'s, else every registered one."""
    from wmrlab.core import controllers

    named = tuple(n for n in re.split(r"[\s,]+", os.environ.get("WMRLAB_TEST_CONTROLLERS", "")) if n)
    unknown = [n for n in named if n not in controllers.names()]
    if unknown:
        raise ValueError(f"WMRLAB_TEST_CONTROLLERS names {', '.join(unknown)}; allowed: "
                         f"{', '.join(controllers.names())}")
    return named or tuple(controllers.names())


def warm_in_processes(processes: int) -> tuple[float, list[str]]:
    """Warm the loops of `warmed_controllers()` in up to `processes` parallel processes.

    Parameters
    ----------
    processes : int
        How many processes share the controllers out (at least one).

    Returns
    -------
    tuple of (float, list of str)
        The wall time in seconds, and one line for each process that failed (its controllers and exit status);
        the tests that simulate those controllers then show why.
    """
    from wmrlab.core import controllers

    # compiled loops dealt out evenly first (they are the cost), laws that run in Python last
    names = sorted(warmed_controllers(), key=lambda name: not controllers.get(name).compiled)
    shares = [names[i::processes] for i in range(max(1, min(processes, len(names))))]
    start = time.monotonic()
    children = [subprocess.Popen([sys.executable, "-c", _WARM, *share]) for share in shares]
    failures = [f"warming the loops of {', '.join(share)} exited with {child.wait()}"
                for share, child in zip(shares, children) if child.wait() != 0]
    return time.monotonic() - start, failures
